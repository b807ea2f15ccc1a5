# Warnings and sanitizers for vtr targets (applied through vtr_compile_options()).
add_library(vtr_compile_options INTERFACE)
target_compile_options(vtr_compile_options INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string at -O3
# (GCC bug 105329); they would break -Werror builds.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(vtr_compile_options INTERFACE -Wno-restrict)
endif()
if(VTR_WERROR)
  target_compile_options(vtr_compile_options INTERFACE -Werror)
endif()
if(VTR_SANITIZE)
  target_compile_options(vtr_compile_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(vtr_compile_options INTERFACE -fsanitize=address,undefined)
endif()
if(VTR_TSAN)
  target_compile_options(vtr_compile_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(vtr_compile_options INTERFACE -fsanitize=thread)
endif()
install(TARGETS vtr_compile_options EXPORT vtrTargets)
