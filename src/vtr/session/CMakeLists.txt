# The session: one runtime and one frame source for as long as the robot runs.
vtr_add_module(session DEPS vtr::runtime)
