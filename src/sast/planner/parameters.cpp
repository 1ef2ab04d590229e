// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/parameters.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace sast {
namespace {

/// `out` with one entry per parameter, each key prefixed by `prefix`.
class Recorder {
 public:
  Recorder(RunParameters& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}

  void flag(const char* key, bool value) { out_.emplace_back(prefix_ + key, value); }
  void integer(const char* key, std::int64_t value) { out_.emplace_back(prefix_ + key, value); }
  void real(const char* key, double value) { out_.emplace_back(prefix_ + key, value); }
  void name(const char* key, const char* value) {
    out_.emplace_back(prefix_ + key, std::string(value));
  }
  Recorder nested(const char* key) const { return Recorder(out_, prefix_ + key + "."); }

 private:
  RunParameters& out_;
  std::string prefix_;
};

const char* orientationName(SampleOrientation o) {
  return o == SampleOrientation::Uniform ? "uniform" : "resting";
}

const char* collisionModelName(CollisionModel m) {
  return m == CollisionModel::Exact ? "exact" : "capsules";
}

void record(Recorder r, const RobotParams& p) {
  r.integer("panda_q7_samples", p.panda_q7_samples);
  r.integer("ik_restarts", p.ik_restarts);
  r.integer("ik_iterations", p.ik_iterations);
  r.integer("ik_seed_table", p.ik_seed_table);
  r.integer("ik_stall_window", p.ik_stall_window);
  r.integer("ik_self_motion_steps", p.ik_self_motion_steps);
  r.real("ik_self_motion_step", p.ik_self_motion_step);
  r.flag("closed_form_ik", p.closed_form_ik);
  r.real("ik_tolerance", p.ik_tolerance);
  r.real("ik_distinct", p.ik_distinct);
  r.real("grasp_clearance", p.grasp_clearance);
  r.integer("cylinder_grasp_angles", p.cylinder_grasp_angles);
  r.real("fingertip_clearance", p.fingertip_clearance);
  r.real("grasp_min_contact", p.grasp_min_contact);
}

void record(Recorder r, const MotionParams& m) {
  r.real("transit_timeout", m.transit_timeout);
  r.real("transfer_timeout", m.transfer_timeout);
  r.real("resolution", m.resolution);
  r.real("waypoint_step", m.waypoint_step);
  r.real("held_tolerance", m.held_tolerance);
  r.real("transfer_clearance", m.transfer_clearance);
  r.real("approach_distance", m.approach_distance);
  r.real("lift_distance", m.lift_distance);
  r.real("straight_step", m.straight_step);
  r.real("straight_tolerance", m.straight_tolerance);
  r.integer("grasp_attempts", m.grasp_attempts);
  r.integer("ik_solutions", m.ik_solutions);
  record(r.nested("robot"), m.robot);
  r.flag("shortcut", m.shortcut);
  r.name("collision_model", collisionModelName(m.collision_model));
}

void record(Recorder r, const SamplerParams& s) {
  r.integer("threads", s.threads);
  r.name("orientation", orientationName(s.orientation));
  r.real("reference_share", s.reference_share);
  r.real("uniform_share", s.uniform_share);
  r.real("settle_time", s.settle_time);
  r.integer("pose_attempts", s.pose_attempts);
  r.integer("queue_size", static_cast<std::int64_t>(s.queue_size));
  r.flag("search_samples", s.search_samples);
}

void record(Recorder r, const SastParams& search) {
  r.real("time_limit", search.time_limit);
  record(r.nested("motion"), search.motion);
  record(r.nested("sampler"), search.sampler);
  r.flag("motion_checks", search.motion_checks);
  r.integer("move_attempts", search.move_attempts);
}

void record(Recorder r, const SimplifyParams& simplify) {
  r.integer("attempts", simplify.attempts);
  r.real("time_limit", simplify.time_limit);
  r.integer("aside_draws", simplify.aside_draws);
  r.integer("aside_tries", simplify.aside_tries);
  record(r.nested("motion"), simplify.motion);
}

void record(Recorder r, const TimingParams& timing) {
  r.real("velocity_scale", timing.velocity_scale);
  r.real("acceleration_scale", timing.acceleration_scale);
  r.real("gripper_time", timing.gripper_time);
}

/// record() of `params` with its keys under `prefix`.
template <class Params>
RunParameters recorded(const Params& params, const char* prefix) {
  RunParameters out;
  record(Recorder(out, prefix), params);
  return out;
}

}  // namespace

RunParameters runParameters(const SastParams& search) { return recorded(search, ""); }

RunParameters runParameters(const SimplifyParams& simplify) {
  return recorded(simplify, "simplify.");
}

RunParameters runParameters(const TimingParams& timing) { return recorded(timing, "timing."); }

void recordParameters(Plan& plan, const RunParameters& values) {
  for (const auto& [key, value] : values) {
    const auto same = [&key = key](const auto& p) { return p.first == key; };
    const auto it = std::find_if(plan.parameters.begin(), plan.parameters.end(), same);
    if (it != plan.parameters.end())
      it->second = value;
    else
      plan.parameters.emplace_back(key, value);
  }
}

}  // namespace sast
