# SPDX-License-Identifier: BSD-3-Clause
target_sources(sast PRIVATE sampler.cpp sast.cpp simplify.cpp tree.cpp)
