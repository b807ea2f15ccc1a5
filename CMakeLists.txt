cmake_minimum_required(VERSION 3.22)
project(vtr VERSION 0.1.0 LANGUAGES CXX)

# Stereo visual teach & repeat. See README.md and docs/.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(VTR_BUILD_TESTS "Build unit and regression tests" ON)
option(VTR_BUILD_BENCHMARKS "Build benchmark programs" ON)
option(VTR_WERROR "Treat warnings as errors" OFF)
option(VTR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VTR_TSAN "Build with ThreadSanitizer (the threaded runtime tests)" OFF)
option(VTR_BUILD_ROS "Build the ROS 1 node, vtr_sim_ros and --bag input when Debian's ROS packages are found" ON)
option(VTR_FUZZ "Build only the libFuzzer targets of fuzz/ (clang; preset fuzz, scripts/fuzz.sh)" OFF)

include(cmake/CompilerOptions.cmake)
include(cmake/VtrModule.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d aruco)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

if(VTR_FUZZ)
  # The fuzz build compiles only the readers its targets exercise, instrumented, from their
  # sources (fuzz/CMakeLists.txt): no module library, app, example, test or benchmark.
  add_subdirectory(fuzz)
  return()
endif()

if(VTR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Modules, bottom of the dependency graph first. Each folder holds one
# namespace (vtr::<module>) and declares itself with vtr_add_module().
set(VTR_MODULES core geometry camera vision odometry io calibration plot eval map localization control
    navigation sim runtime session serialize report sources observers passes config)
foreach(module IN LISTS VTR_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/vtr/${module}/CMakeLists.txt)
    add_subdirectory(src/vtr/${module})
  endif()
endforeach()

add_subdirectory(console)
if(VTR_BUILD_ROS)
  add_subdirectory(ros)
endif()
add_subdirectory(apps/vtr)
option(VTR_BUILD_EXAMPLES "Build the examples" ON)
if(VTR_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(VTR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/Install.cmake)
