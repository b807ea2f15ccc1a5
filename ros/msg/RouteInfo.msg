# A route of the map folder (the catalogue, map::RouteInfo).
string name
string file
bool usable            # false: it cannot be opened (error says why)
string error
bool complete          # false: a teach that did not finish
float64 length_m
uint32 submaps
uint32 passes          # repeat passes stored
uint32 experiences
