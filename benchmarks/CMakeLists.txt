# Benchmark programs: each *.cpp here becomes vtr_bench_<name>. They print
# figures (speed, memory, accuracy); they are not tests.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
get_property(vtr_module_targets GLOBAL PROPERTY VTR_MODULE_TARGETS)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(vtr_bench_${name} ${src})
  target_link_libraries(vtr_bench_${name} PRIVATE ${vtr_module_targets} vtr_map_testing
                        vtr_compile_options)
  if(name STREQUAL "console_overhead")
    target_link_libraries(vtr_bench_${name} PRIVATE vtr_console)
  endif()
  target_compile_definitions(vtr_bench_${name} PRIVATE
    VTR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
