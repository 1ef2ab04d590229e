# SPDX-License-Identifier: BSD-3-Clause
# The embedded physics: collision-free and stable arrangements; problem shapes as DART shapes.
sast_module(sim SOURCES dart_shape.cpp simulator.cpp
            DEPENDS core PUBLIC dart dart-collision-bullet dart-collision-ode)
