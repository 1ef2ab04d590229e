# SPDX-License-Identifier: BSD-3-Clause
# Seeded generators of the paper's problem families.
sast_module(problems SOURCES generators.cpp DEPENDS core PRIVATE fmt::fmt)
