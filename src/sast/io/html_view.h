// SPDX-License-Identifier: BSD-3-Clause
// The HTML replay: one self-contained page (scene data + the bundled three.js viewer of web/)
// that shows a problem and animates a plan, offline from disk.
#pragma once

#include <cstddef>
#include <string>

#include "sast/core/params.h"
#include "sast/core/plan.h"
#include "sast/core/problem.h"

namespace sast {

/// How the replay samples a plan's motions; described once, in Described<HtmlViewParams>.
struct HtmlViewParams {
  double max_joint_step = 0.05;

  /// The most frames a replay may have (about 1.5 kB each for the Panda); a plan that needs more
  /// at max_joint_step is an InputError that says so.
  static constexpr std::size_t kMaxFrames = 100000;
};

template <>
struct Described<HtmlViewParams> {
  static constexpr const char* name = "HtmlViewParams";
  template <class V>
  static void fields(V& v) {
    // Each TRANSIT/TRANSFER segment between two waypoints is split linearly in joint space (the
    // motion the plan stands for).
    v(&HtmlViewParams::max_joint_step,
      ParamInfo("max_joint_step", "rad", 1e-3, 1,
                "largest joint motion between two frames of the animation"));
  }
};

/// The viewer's scene data as JSON, format "sast-view/1":
///  - obstacles [{name, shape, pose}], objects [{name, shape}], start, goal: poses are
///    [x, y, z, qx, qy, qz, qw], shapes {type: box|sphere|cylinder|capsule, size|radius, length};
///  - robot: {links: [{link, shape}]}, the robot's collision primitives;
///  - arrangements: the plan's, or [start, goal] without a plan;
///  - plan: null or {solved, seed, stats, steps: [{object, from_on, to_on, frame,
///    transfer_frame}]}: from_on / to_on name what the object rests on before / after the step
///    (empty if nothing), frame and transfer_frame are where the step's TRANSIT and TRANSFER begin;
///  - frames: [{arrangement, step, phase, links, held?, t?}]: phase is start, transit, transfer or
///    goal; links the world poses of the robot's primitives, flattened; held the world pose of the
///    held object during a TRANSFER (TCP pose * grasp^-1); t (a timed plan's frames only) the time
///    in s, frames then sampled from the timing (at most 1/30 s apart), the arm standing still
///    while the gripper closes or opens.
/// Without a plan there are two frames: the start and the goal arrangement, the robot at q_start.
/// Throws InputError when the plan does not fit the problem (object index, joint vector size,
/// arrangement count).
std::string sceneJson(const Problem& problem, const Plan* plan = nullptr,
                      const HtmlViewParams& params = {});

/// False in a build configured with -DSAST_WITH_VIEWER=OFF, where htmlView() and saveHtmlView()
/// throw InputError: the page needs the viewer script bundled at build time.
bool htmlViewAvailable();

/// The whole HTML page: sceneJson() and the viewer script, needing no network.
std::string htmlView(const Problem& problem, const Plan* plan = nullptr,
                     const HtmlViewParams& params = {});

/// Writes htmlView() to `path` atomically; throws InputError when it cannot be written.
void saveHtmlView(const Problem& problem, const Plan* plan, const std::string& path,
                  const HtmlViewParams& params = {});

}  // namespace sast
