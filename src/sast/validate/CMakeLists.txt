# SPDX-License-Identifier: BSD-3-Clause
# The independent plan validator behind `sast validate`, and the problem check of `sast check`,
# which asks the motion planner (motion) for the grasps and IK solutions the planner would use
# rather than keeping a second copy of SampleGraspConfs. The validator itself uses no motion.
sast_module(validate SOURCES validator.cpp scene.cpp replay.cpp problem_check.cpp
            DEPENDS core robot sim motion PRIVATE fmt::fmt)
