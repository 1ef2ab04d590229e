# SPDX-License-Identifier: BSD-3-Clause
target_sources(sast PRIVATE validator.cpp scene.cpp replay.cpp)
