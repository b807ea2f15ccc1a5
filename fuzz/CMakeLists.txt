# libFuzzer targets for vtr's readers of untrusted input (docs/testing.md, "Fuzzing";
# run them with scripts/fuzz.sh). Configure with the `fuzz` preset (clang).
#
# Only the sources the targets need are compiled, from src/vtr, with coverage instrumentation
# and ASan + UBSan (`-fsanitize=fuzzer-no-link,address,undefined`); the targets themselves link
# libFuzzer (`-fsanitize=fuzzer`). Building whole modules would take several times longer: the
# config reader alone pulls in every module through runtime::Config. A link error after a
# refactor means a list below needs the file the code moved to.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VTR_FUZZ needs clang (libFuzzer): configure with --preset fuzz")
endif()

set(vtr_src ${PROJECT_SOURCE_DIR}/src/vtr)
# -O1 and line tables: quick to build, readable stack traces. Assertions stay on (no NDEBUG),
# and libstdc++ checks its containers' indices.
set(vtr_fuzz_flags -O1 -gline-tables-only -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS
    -fsanitize=address,undefined -fno-sanitize-recover=all)

add_library(vtr_fuzz_options INTERFACE)
target_compile_options(vtr_fuzz_options INTERFACE -Wall -Wextra -Wpedantic ${vtr_fuzz_flags})
target_link_options(vtr_fuzz_options INTERFACE -fsanitize=address,undefined)
target_include_directories(vtr_fuzz_options INTERFACE ${PROJECT_SOURCE_DIR}/src)

# The heavy headers (Eigen, OpenCV, yaml-cpp) precompiled once for the libraries and once for
# the targets: a third less build time.
add_library(vtr_fuzz_pch_library STATIC fuzz_pch.cpp)
target_compile_options(vtr_fuzz_pch_library PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(vtr_fuzz_pch_library PUBLIC vtr_fuzz_options Eigen3::Eigen opencv_core
                      yaml-cpp)
target_precompile_headers(vtr_fuzz_pch_library PRIVATE fuzz_pch.hpp)
add_library(vtr_fuzz_pch_target STATIC fuzz_pch.cpp)
target_compile_options(vtr_fuzz_pch_target PRIVATE -fsanitize=fuzzer)
target_link_libraries(vtr_fuzz_pch_target PUBLIC vtr_fuzz_options Eigen3::Eigen opencv_core
                      yaml-cpp)
target_precompile_headers(vtr_fuzz_pch_target PRIVATE fuzz_pch.hpp)
# One PCH needs one code model: the target side is built as the compiler's default (no -fPIC).
set_target_properties(vtr_fuzz_pch_target PROPERTIES POSITION_INDEPENDENT_CODE OFF)

# vtr_fuzz_library(NAME SOURCES <files under src/vtr> LIBS <libraries>)
function(vtr_fuzz_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${vtr_src}/)
  add_library(${name} STATIC ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_libraries(${name} PUBLIC vtr_fuzz_options ${ARG_LIBS})
  target_precompile_headers(${name} REUSE_FROM vtr_fuzz_pch_library)
endfunction()

vtr_fuzz_library(vtr_fuzz_core SOURCES core/text_file.cpp core/yaml_text.cpp LIBS yaml-cpp)
vtr_fuzz_library(vtr_fuzz_geometry SOURCES geometry/se3.cpp geometry/rotations.cpp LIBS Eigen3::Eigen)
vtr_fuzz_library(vtr_fuzz_camera SOURCES camera/stereo_rig.cpp camera/raw_stereo.cpp
                 LIBS vtr_fuzz_geometry opencv_core opencv_imgproc opencv_calib3d)
vtr_fuzz_library(vtr_fuzz_io
  SOURCES io/dataset_files.cpp io/rig_file.cpp io/rig_reader.cpp io/trajectory_io.cpp
          io/kitti_raw_dataset.cpp io/euroc_calibration.cpp io/euroc_dataset.cpp
          io/karlsruhe_dataset.cpp io/vtr_dataset.cpp io/file_stereo_dataset.cpp
          io/pose_interpolation.cpp io/stereo_dataset.cpp io/image_header.cpp io/output_file.cpp
  LIBS vtr_fuzz_core vtr_fuzz_camera opencv_imgcodecs yaml-cpp)
vtr_fuzz_library(vtr_fuzz_map
  SOURCES map/submap_codec.cpp map/map_metadata.cpp map/map_store.cpp map/map_store_teach.cpp
          map/map_store_experiences.cpp map/sqlite_db.cpp map/map_schema.cpp
          map/map_migration.cpp map/experience.cpp map/experience_table.cpp map/file_lock.cpp
          map/submap_table.cpp map/wal_guard.cpp map/map_store_files.cpp vision/stereo_frame.cpp
  LIBS vtr_fuzz_camera SQLite::SQLite3)
vtr_fuzz_library(vtr_fuzz_sim
  SOURCES sim/world_file.cpp sim/route.cpp sim/route_generator.cpp sim/world.cpp sim/terrain.cpp
          sim/top_down_map.cpp sim/rover.cpp sim/route_clearance.cpp sim/object_footprint.cpp
  LIBS vtr_fuzz_core vtr_fuzz_camera yaml-cpp)
set_source_files_properties(${vtr_src}/sim/world_file.cpp PROPERTIES
  COMPILE_DEFINITIONS VTR_WORLDS_DIR="${PROJECT_SOURCE_DIR}/config/worlds")
vtr_fuzz_library(vtr_fuzz_config
  SOURCES config/config_file.cpp config/yaml_reader.cpp config/yaml_writer.cpp
          config/scalar_text.cpp config/field_range.cpp config/suggest.cpp config/extra_checks.cpp
          map/submap_builder_config.cpp localization/localization_config.cpp
          control/path_tracker_config.cpp navigation/route_types.cpp navigation/start_search.cpp
          navigation/experience_config.cpp navigation/obstacle_config.cpp
          runtime/sensor_health.cpp
  LIBS vtr_fuzz_core vtr_fuzz_geometry opencv_core yaml-cpp)

add_library(vtr_fuzz_support STATIC fuzz_support.cpp recording.cpp map_fixtures.cpp)
target_link_libraries(vtr_fuzz_support PUBLIC vtr_fuzz_map)
target_compile_options(vtr_fuzz_support PRIVATE -fsanitize=fuzzer)
target_precompile_headers(vtr_fuzz_support REUSE_FROM vtr_fuzz_pch_target)
set_target_properties(vtr_fuzz_support PROPERTIES POSITION_INDEPENDENT_CODE OFF)

# One executable per target: fuzz_<name> from <name>.cpp.
add_custom_target(vtr_fuzz)
function(vtr_fuzz_target name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE vtr_fuzz_support ${ARGN})
  target_precompile_headers(fuzz_${name} REUSE_FROM vtr_fuzz_pch_target)
  set_target_properties(fuzz_${name} PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  add_dependencies(vtr_fuzz fuzz_${name})
endfunction()

vtr_fuzz_target(submap_codec vtr_fuzz_map)
vtr_fuzz_target(map_metadata vtr_fuzz_map)
vtr_fuzz_target(rig_file vtr_fuzz_io)
vtr_fuzz_target(world_file vtr_fuzz_sim)
vtr_fuzz_target(config_file vtr_fuzz_config)
vtr_fuzz_target(calib_text vtr_fuzz_io)
vtr_fuzz_target(trajectory vtr_fuzz_io)
vtr_fuzz_target(map_store_file vtr_fuzz_map)
vtr_fuzz_target(map_store_rows vtr_fuzz_map)
vtr_fuzz_target(kitti_dataset vtr_fuzz_io)
vtr_fuzz_target(euroc_dataset vtr_fuzz_io)
vtr_fuzz_target(vtr_dataset vtr_fuzz_io)
vtr_fuzz_target(karlsruhe_dataset vtr_fuzz_io)
