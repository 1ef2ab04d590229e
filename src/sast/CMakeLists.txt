# SPDX-License-Identifier: BSD-3-Clause
# One folder = one module; each adds its sources to the `sast` target.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(problems)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(validate)
add_subdirectory(motion)
add_subdirectory(planner)
add_subdirectory(bench)
