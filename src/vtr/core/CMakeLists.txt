vtr_add_module(core)
