# SPDX-License-Identifier: BSD-3-Clause
# The independent plan validator behind `sast validate`, and the problem check of `sast check`.
sast_module(validate SOURCES validator.cpp scene.cpp replay.cpp problem_check.cpp
            DEPENDS core robot sim PRIVATE fmt::fmt)
