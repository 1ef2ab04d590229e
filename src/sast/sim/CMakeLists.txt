# SPDX-License-Identifier: BSD-3-Clause
# The embedded physics: collision-free and stable arrangements.
sast_module(sim SOURCES simulator.cpp DEPENDS core PUBLIC dart dart-collision-bullet dart-collision-ode)
