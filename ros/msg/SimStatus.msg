# vtr_sim_ros: the simulated rover, after every frame (true values, for tests and demos).
Header header
string world
string mode           # pilot, cmd_vel, still
string driver         # what drove the last frame: still, pilot, runtime (cmd_vel)
float64 x             # true vehicle pose in the world (m, rad)
float64 y
float64 yaw
float64 route_s       # closest point on the world's route (m)
float64 route_lateral_m
float64 route_length_m
bool pilot_done       # the teach pilot reached the route's end (or pilot_stop_m)
uint64 frames
float64 render_ms
