vtr_add_module(plot DEPS PkgConfig::CAIRO)
