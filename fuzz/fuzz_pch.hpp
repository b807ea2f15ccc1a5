// Precompiled for the fuzz build (fuzz/CMakeLists.txt): the heavy headers most of its sources
// include, parsed once per library group instead of once per file.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>
