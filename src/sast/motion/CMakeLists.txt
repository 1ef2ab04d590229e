#SPDX - License - Identifier : BSD - 3 - Clause
target_sources(sast PRIVATE collision_scene.cpp motion_planner.cpp)
