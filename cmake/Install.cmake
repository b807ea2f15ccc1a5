# Export every module so another CMake project can find_package(vtr) and link
# vtr::vtr (all modules) or a single vtr::<module>.
include(CMakePackageConfigHelpers)
get_property(vtr_module_targets GLOBAL PROPERTY VTR_MODULE_TARGETS)
add_library(vtr_all INTERFACE)
add_library(vtr::vtr ALIAS vtr_all)
set_target_properties(vtr_all PROPERTIES EXPORT_NAME vtr)
target_link_libraries(vtr_all INTERFACE ${vtr_module_targets})
install(TARGETS vtr_all EXPORT vtrTargets)
install(EXPORT vtrTargets NAMESPACE vtr:: DESTINATION lib/cmake/vtr)
configure_package_config_file(cmake/vtrConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vtrConfig.cmake INSTALL_DESTINATION lib/cmake/vtr)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vtrConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vtrConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vtrConfigVersion.cmake DESTINATION lib/cmake/vtr)
