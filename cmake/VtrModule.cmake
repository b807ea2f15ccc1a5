# vtr_add_module(NAME DEPS <targets...>)
#
# Builds src/vtr/NAME/*.cpp (except *_test.cpp) into the static library
# vtr_NAME (alias vtr::NAME), and every *_test.cpp beside it into the test
# executable vtr_NAME_tests registered with CTest. Sources are globbed so a
# new file needs no CMake edit.
function(vtr_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;TEST_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(tests)
    list(REMOVE_ITEM sources ${tests})
  endif()
  set(target vtr_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE vtr_compile_options)
  else()  # header-only module
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  add_library(vtr::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY VTR_MODULE_TARGETS ${target})
  install(TARGETS ${target} EXPORT vtrTargets ARCHIVE DESTINATION lib)
  # testing/ holds test fakes and helpers: not part of the installed library.
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION include/vtr/${name}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "testing" EXCLUDE)
  if(VTR_BUILD_TESTS AND tests)
    add_executable(${target}_tests ${tests})
    target_link_libraries(${target}_tests PRIVATE ${target} ${ARG_TEST_DEPS}
                          GTest::gtest_main vtr_compile_options)
    target_compile_definitions(${target}_tests PRIVATE
      VTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      VTR_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
    gtest_discover_tests(${target}_tests
      PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" LABELS ${name}
      DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
