# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets of the two loaders (clang only; scripts/fuzz builds and runs them). They are
# built from the loaders' own sources, which need neither DART nor OMPL, so that a fuzz build
# compiles a handful of files instead of the whole library.
set(SAST_SRC ${PROJECT_SOURCE_DIR}/src/sast)
add_library(sast_fuzz_loaders STATIC
  ${SAST_SRC}/core/error.cpp ${SAST_SRC}/core/pose.cpp ${SAST_SRC}/core/problem.cpp
  ${SAST_SRC}/core/symmetry.cpp
  ${SAST_SRC}/io/problem_io.cpp ${SAST_SRC}/io/file_io.cpp ${SAST_SRC}/io/plan_io.cpp)
target_include_directories(sast_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sast_fuzz_loaders PUBLIC Eigen3::Eigen PRIVATE yaml-cpp
                      nlohmann_json::nlohmann_json)
foreach(loader problem plan)
  add_executable(fuzz_${loader} fuzz_${loader}.cpp)
  target_link_libraries(fuzz_${loader} PRIVATE sast_fuzz_loaders)
  target_compile_options(fuzz_${loader} PRIVATE -Wall -Wextra -fsanitize=fuzzer)
  target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${loader} PRIVATE
    SAST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endforeach()
