# The one serializer to JSON (nlohmann-json): snapshots, pass outcomes and summaries, the route
# catalogue, repeat summaries (summary.json).
find_package(nlohmann_json 3 REQUIRED)
vtr_add_module(serialize DEPS vtr::runtime vtr::map vtr::eval nlohmann_json::nlohmann_json)
