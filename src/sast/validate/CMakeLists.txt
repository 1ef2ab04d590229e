# SPDX-License-Identifier: BSD-3-Clause
# The independent plan validator behind `sast validate`.
sast_module(validate SOURCES validator.cpp scene.cpp replay.cpp DEPENDS core robot sim
            PRIVATE fmt::fmt)
