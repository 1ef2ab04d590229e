# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets of the two loaders (clang only; scripts/fuzz builds and runs them). They are
# built from the sources of the modules core and io (taken from those targets, so that a file
# added there is fuzzed too), which need no DART (the HTML replay, which does, is sast::viewer):
# a fuzz build compiles a handful of files instead of the whole library.
set(SAST_SRC ${PROJECT_SOURCE_DIR}/src/sast)
get_target_property(fuzz_core_sources sast_core SOURCES)
list(TRANSFORM fuzz_core_sources PREPEND ${SAST_SRC}/core/)
get_target_property(fuzz_io_sources sast_io SOURCES)
list(TRANSFORM fuzz_io_sources PREPEND ${SAST_SRC}/io/)
add_library(sast_fuzz_loaders STATIC ${fuzz_core_sources} ${fuzz_io_sources})
target_include_directories(sast_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR}/src)
# What the modules define for their users (SAST_VERSION).
target_compile_definitions(sast_fuzz_loaders PUBLIC
  $<TARGET_PROPERTY:sast_core,INTERFACE_COMPILE_DEFINITIONS>)
target_link_libraries(sast_fuzz_loaders PUBLIC Eigen3::Eigen PRIVATE yaml-cpp spdlog::spdlog
                      nlohmann_json::nlohmann_json)
foreach(loader problem plan)
  add_executable(fuzz_${loader} fuzz_${loader}.cpp)
  target_link_libraries(fuzz_${loader} PRIVATE sast_fuzz_loaders)
  target_compile_options(fuzz_${loader} PRIVATE ${SAST_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${loader} PRIVATE
    SAST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endforeach()
