# Frame sources: the simulator and recordings as the runtime's cameras, fault injection.
vtr_add_module(sources DEPS vtr::runtime vtr::sim vtr::io)
