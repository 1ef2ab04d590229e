# SPDX-License-Identifier: BSD-3-Clause
# The paper's experiments: OMPL benchmark log, Tables I-III.
sast_module(experiments SOURCES bench_log.cpp bench_log_read.cpp bench_summary.cpp benchmark.cpp
            DEPENDS core problems planner io validate PRIVATE fmt::fmt)
