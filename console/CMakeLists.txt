# vtr console: the browser console and its JSON API, an edge on the session (not a module of
# the library: it links HTTP). The page in web/ is built into the program.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

file(GLOB web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(web_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${web_cpp}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUT=${web_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/web_assets.cmake
  COMMENT "Building the console page into the program")

file(GLOB console_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER console_sources EXCLUDE REGEX "_test\\.cpp$")
add_library(vtr_console STATIC ${console_sources} ${web_cpp})
target_include_directories(vtr_console PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vtr_console PUBLIC vtr::session vtr::sources vtr::serialize vtr::observers
                      vtr::report PkgConfig::HTTPLIB PRIVATE vtr_compile_options)

if(VTR_BUILD_TESTS)
  file(GLOB console_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  add_executable(vtr_console_tests ${console_tests})
  target_link_libraries(vtr_console_tests PRIVATE vtr_console vtr::passes GTest::gtest_main
                        vtr_compile_options)
  target_include_directories(vtr_console_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  gtest_discover_tests(vtr_console_tests
    PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" LABELS console DISCOVERY_TIMEOUT 60)
endif()

if(VTR_BUILD_TESTS)
  # The page in a real browser: Debian's chromium and chromium-driver, python3-selenium.
  add_test(NAME Console.Browser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser_test.py
                   $<TARGET_FILE:vtr> ${CMAKE_CURRENT_BINARY_DIR}/browser-artifacts)
  set_tests_properties(Console.Browser PROPERTIES TIMEOUT 600 LABELS console
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
