# vtr's state after every processed frame and every change of mode: the runtime's snapshot.
# header.stamp: the frame's stamp; header.frame_id: the vehicle frame.
Header header
uint64 sequence
bool frame                 # false: published for a change of mode or a command
string mode                # idle, teaching, repeating, paused, stopped
string paused_from         # teaching or repeating while paused
string route               # of the pass (empty when none runs)
uint32 pass                # the pass running or paused (0: none)
# The command as sent on this frame (REP 103: m/s, rad/s)
float64 v
float64 omega
# Repeat (while a repeat runs)
int64 submap               # current submap id (-1: none)
uint32 route_index         # its position in the route
uint32 route_submaps
bool reverse
bool starting              # still localizing the start
bool localized
int32 inliers
int32 matches
float64 lateral_error_m    # estimated
float64 heading_error_rad  # estimated
float64 route_distance_m   # along the route in the driving direction
float64 route_to_go_m
float64 unlocalized_distance_m
string route_state
# Obstacle check ahead (forward repeats): off, clear, slowing, stopped, detouring
string obstacle_state
float64 obstacle_distance_m  # front to the nearest obstacle along the route (-1: none seen)
uint32 obstacle_stops        # stops for an obstacle in this pass
float64 detour_offset_m      # + left: the detour's offset from the taught path here (0: on it)
uint32 detours               # detours around an obstacle begun in this pass
# Teach (while a teach runs)
float64 taught_length_m
uint32 submaps_written
bool tracked
# Cost (ms) and counters
float64 pipeline_ms
float64 handover_ms
uint64 received
uint64 processed
uint64 dropped
uint64 rejected_stamps
string frame_fault         # this frame was skipped for this fault (empty: none)
# Why stopped, the last refusal, the last event, the last outcome
string stop_code
string stop_reason
string refusal_command
string refusal_code
string refusal_reason
string last_event
PassResult last_outcome
