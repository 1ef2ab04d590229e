# SPDX-License-Identifier: BSD-3-Clause
# SAST (the paper's Algorithms 1-3), its trees, SampleArrangement and simplification.
sast_module(planner SOURCES parameters.cpp sampler.cpp sast.cpp search.cpp simplify.cpp tree.cpp
            DEPENDS core sim motion PRIVATE fmt::fmt)
