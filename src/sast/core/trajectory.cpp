// SPDX-License-Identifier: BSD-3-Clause
#include "sast/core/trajectory.h"

#include <algorithm>

namespace sast {

TrajectoryPoint stateAt(const TimedPath& path, double time) {
  const auto after =
      std::upper_bound(path.begin(), path.end(), time,
                       [](double t, const TrajectoryPoint& p) { return t < p.time; });
  if (after == path.begin()) return path.front();
  const TrajectoryPoint& p = *(after - 1);
  if (after == path.end()) return p;
  const double dt = time - p.time;
  TrajectoryPoint s = p;
  s.time = time;
  s.position = p.position + p.velocity * dt + 0.5 * dt * dt * p.acceleration;
  s.velocity = p.velocity + p.acceleration * dt;
  return s;
}

double duration(const std::vector<StepTiming>& timing) {
  return timing.empty() ? 0.0 : timing.back().open.end;
}

}  // namespace sast
