# Frame sources: the simulator and recordings as the runtime's cameras, fault injection.
vtr_add_module(sources DEPS vtr::session vtr::sim vtr::io)
