# SPDX-License-Identifier: BSD-3-Clause
# The arm's TRANSIT and TRANSFER motions over OMPL.
sast_module(motion SOURCES capsule_scene.cpp collision_scene.cpp grasp_confs.cpp motion_planner.cpp
                   motion_queries.cpp straight_segments.cpp trajectory.cpp
            DEPENDS core robot sim PUBLIC ${OMPL_LIBRARIES} Threads::Threads PRIVATE spdlog::spdlog)
target_include_directories(sast_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
