# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (Google Benchmark): built with the project, run by hand, never by CTest.
find_package(benchmark REQUIRED)
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE sast::sast benchmark::benchmark)
# The shape scenes it shares with the simulator tests.
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(bench_sim PRIVATE ${SAST_WARNINGS})

# Agreement of the incremental stability checks with the full ones (docs/simulator.md).
add_executable(sim_agreement sim_agreement.cpp)
target_link_libraries(sim_agreement PRIVATE sast::sast)
target_compile_options(sim_agreement PRIVATE ${SAST_WARNINGS})

# IK per successful solve: built-in Panda, URDF arms in closed form and generic (docs/robot.md).
add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE sast::sast benchmark::benchmark)
target_compile_options(bench_ik PRIVATE ${SAST_WARNINGS})
target_compile_definitions(bench_ik PRIVATE SAST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
target_include_directories(bench_ik PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# TRANSIT and TRANSFER queries on a 6-cube scene, both collision models (docs/motion.md).
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE sast::sast benchmark::benchmark)
target_compile_options(bench_motion PRIVATE ${SAST_WARNINGS})
# The motion scenes it shares with the motion tests (tests/motion/scenes.h).
target_include_directories(bench_motion PRIVATE ${PROJECT_SOURCE_DIR}/tests)
