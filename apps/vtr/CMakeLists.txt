# The vtr command-line program: a thin edge over the core modules.
file(GLOB vtr_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vtr ${vtr_cli_sources})
get_property(vtr_module_targets GLOBAL PROPERTY VTR_MODULE_TARGETS)
find_package(spdlog REQUIRED)
target_link_libraries(vtr PRIVATE ${vtr_module_targets} vtr_console spdlog::spdlog
                      vtr_compile_options)
target_include_directories(vtr PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vtr PRIVATE VTR_VERSION="${PROJECT_VERSION}")
# --bag input (bag_options.cpp) when the rosbag reader is built (ros/bag, docs/ros.md).
if(TARGET vtr_ros_bag)
  target_link_libraries(vtr PRIVATE vtr_ros_bag)
  target_compile_definitions(vtr PRIVATE VTR_WITH_ROSBAG)
endif()
install(TARGETS vtr RUNTIME DESTINATION bin)

if(VTR_BUILD_TESTS)
  # Bad input through the CLI: clear messages and a non-zero exit, never a crash.
  add_test(NAME Cli.BadInput
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_bad_input_test.sh $<TARGET_FILE:vtr>
                   ${PROJECT_SOURCE_DIR}/../shared/data)
  # Output folders refused when not empty unless --overwrite, which clears only vtr's files;
  # output files checked before any work.
  add_test(NAME Cli.OutputFolders
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_output_folder_test.sh $<TARGET_FILE:vtr>)
  # vtr map info: the length along the route; refuses what a repeat refuses (broken edges,
  # disagreeing versions). vtr map show --out as an output folder.
  add_test(NAME Cli.MapInfo
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_map_info_test.sh $<TARGET_FILE:vtr>
                   ${PROJECT_SOURCE_DIR}/../shared/data)
  set_tests_properties(Cli.OutputFolders Cli.MapInfo PROPERTIES TIMEOUT 600
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Devices, FIFOs, huge files and images, multi-document YAML and unrunnable config values.
  add_test(NAME Cli.FileLimits
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_file_limits_test.sh $<TARGET_FILE:vtr>
                   ${PROJECT_SOURCE_DIR}/../shared/data)
  set_tests_properties(Cli.FileLimits PROPERTIES TIMEOUT 300)
  # SIGINT / SIGTERM during teach and repeat: a clean stop, one line, exit 130 / 143.
  add_test(NAME Cli.Signals
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_signal_test.sh $<TARGET_FILE:vtr>
                   ${PROJECT_SOURCE_DIR}/../shared/data)
  set_tests_properties(Cli.Signals PROPERTIES TIMEOUT 400
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
  # Hardening II: outputs equal to inputs, stale WALs, refused runs, a full disk, frames
  # counted as what happened to them, passes stored as printed (tests/cli_hardening_test.sh).
  add_test(NAME Cli.Hardening
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_hardening_test.sh $<TARGET_FILE:vtr>
                   ${PROJECT_SOURCE_DIR}/../shared/data)
  set_tests_properties(Cli.Hardening PROPERTIES TIMEOUT 600)
  # vtr demo --long on a 40 m generated route: 5 Hz at 1 m/s, memory samples per pass, the
  # chained teach reconstruction (the 2 km run is a benchmark: docs/benchmarks.md).
  add_test(NAME Cli.DemoLong
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_demo_long_test.sh $<TARGET_FILE:vtr>)
  set_tests_properties(Cli.DemoLong PROPERTIES TIMEOUT 300
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
