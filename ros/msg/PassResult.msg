# How a pass ended, or why it did not start (the runtime's PassOutcome and CommandResult).
# outcome: "completed" (a repeat reached the end of its route; a teach was ended and saved),
#          "stopped" (code: operator, watchdog, sensor_fault, localization_lost, off_path,
#                     start_failed, map_unusable, error, shutdown, obstacle, turned_back,
#                     source_ended),
#          "cancelled" (a teach cancelled), or
#          "refused" (the command was not accepted; code: busy, no_such_route, invalid_name,
#                     route_exists, map_unusable, timed_out, shutting_down, ...).
uint32 pass            # the runtime's pass id (0: none started)
string kind            # "teach" or "repeat"
string route
string outcome
string code            # "none" when completed
string reason          # in words, for a person
# What the runtime saw (no ground truth):
uint32 frames
float64 wall_s
float64 distance_m         # teach: taught length (VO); repeat: driven (VO)
float64 localized_fraction # repeat: of the distance driven, localized against the map
float64 longest_dropout_m  # repeat: longest stretch on visual odometry alone
float64 max_lateral_error_m  # repeat: estimated
float64 route_distance_m   # repeat: along the route when it ended
float64 route_length_m
uint32 handoffs
uint32 experiences_stored
uint32 submaps             # teach: written
