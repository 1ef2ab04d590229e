// SPDX-License-Identifier: BSD-3-Clause
// The Python module `sast`: a thin pybind11 layer over the library (docs/python.md). Every
// function and class here forwards to one library entry point; long calls run without the GIL
// and stop on Ctrl-C (interruptible.h).
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <spdlog/spdlog.h>

#include <optional>
#include <string>

#include "casters.h"
#include "fields.h"
#include "interruptible.h"
#include "params.h"
#include "sast/core/error.h"
#include "sast/core/log.h"
#include "sast/io/html_view.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/io/trajectory_io.h"
#include "sast/motion/trajectory.h"
#include "sast/planner/parameters.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/problems/generators.h"
#include "sast/validate/problem_check.h"
#include "sast/validate/validator.h"

namespace py = pybind11;
using namespace pybind11::literals;
using sast::python::Fields;
using sast::python::interruptible;
using sast::python::OneCallAtATime;
using sast::python::Params;

namespace sast {
namespace {

/// spdlog's name of `level` ("warning").
std::string levelName(spdlog::level::level_enum level) {
  const auto name = spdlog::level::to_string_view(level);
  return std::string(name.data(), name.size());
}

/// spdlog's level names, comma-separated.
std::string logLevelNames() {
  std::string out;
  for (int l = spdlog::level::trace; l < spdlog::level::n_levels; ++l)
    out += (out.empty() ? "" : ", ") + levelName(static_cast<spdlog::level::level_enum>(l));
  return out;
}

void bindData(py::module_& m) {
  py::class_<Problem>(m, "Problem",
                      "An object reconfiguration problem (docs/formats.md, problem file). "
                      "Immutable: build one with load(), from_yaml(), from_dict() or generate().")
      .def_static("load", &loadProblem, "path"_a, "Reads a problem file (YAML).")
      .def_static("from_yaml", &parseProblem, "text"_a, "file"_a = "<string>",
                  "Parses problem YAML; `file` names it in error messages and is the base of "
                  "relative paths (robot.urdf).")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::string& file) {
            // JSON is YAML: the dict goes through the problem file's own parser and checks.
            const std::string text =
                py::module_::import("json").attr("dumps")(d).cast<std::string>();
            return parseProblem(text, file);
          },
          "problem"_a, "file"_a = "<dict>",
          "The problem a dict shaped like the problem file describes (what yaml.safe_load of "
          "one gives); relative paths are relative to the working directory.")
      .def(
          "save", [](const Problem& p, const std::string& path) { saveProblem(p, path); }, "path"_a,
          "Writes the problem file (YAML), atomically.")
      .def("to_yaml", &problemToYaml, "The problem file's text, which from_yaml() reads back.")
      .def_property_readonly("name", &Problem::name)
      .def_property_readonly(
          "object_names",
          [](const Problem& p) {
            std::vector<std::string> names;
            for (const Object& o : p.objects()) names.push_back(o.name);
            return names;
          },
          "The movable objects' names; a plan's object indices index this list.")
      .def_property_readonly("obstacle_names",
                             [](const Problem& p) {
                               std::vector<std::string> names;
                               for (const Obstacle& o : p.obstacles()) names.push_back(o.name);
                               return names;
                             })
      .def_property_readonly("start", &Problem::start, "The start arrangement: a pose per object.")
      .def_property_readonly("goal", &Problem::goal, "The goal arrangement: a pose per object.")
      .def_property_readonly(
          "robot_start",
          [](const Problem& p) {
            const std::vector<double>& q = p.robot().start;
            return JointVector(
                Eigen::Map<const JointVector>(q.data(), static_cast<Eigen::Index>(q.size())));
          },
          "q_start, one value per arm joint (rad; m for a prismatic joint).")
      .def("object_index", &Problem::objectIndex, "name"_a,
           "Index of the object called `name`, or -1.")
      .def("__repr__", [](const Problem& p) {
        return "<sast.Problem '" + p.name() + "': " + std::to_string(p.objects().size()) +
               " objects, " + std::to_string(p.obstacles().size()) + " obstacles>";
      });

  m.def("problem_families", &problemFamilies, "The families generate() knows.");
  m.def("generate", &generate, "family"_a, "seed"_a = 1, "objects"_a = 0,
        "A problem of a family (`sast generate FAMILY --seed N --objects K`): the same family, "
        "seed and count give the same problem; `objects` is the number of cubes of 'stacks' "
        "(0: its default, 6).");

  py::class_<PlanStats> stats(m, "PlanStats", "What a planner run cost.");
  Fields<PlanStats>(stats, "PlanStats")
      .readonly("solve_time", &PlanStats::solve_time, "s, search")
      .readonly("simplify_time", &PlanStats::simplify_time, "s, simplification")
      .readonly("raw_length", &PlanStats::raw_length, "steps before simplification")
      .readonly("length", &PlanStats::length, "steps after simplification")
      .readonly("nodes", &PlanStats::nodes, "arrangement tree vertices")
      .readonly("stability_checks", &PlanStats::stability_checks)
      .readonly("motion_plans", &PlanStats::motion_plans);

  py::class_<PlanStep> step(m, "PlanStep",
                            "One pick-and-place move: TRANSIT to the pick configuration, then "
                            "TRANSFER of `object` held at `grasp` to the place configuration.");
  step.def(py::init<>());
  Fields<PlanStep>(step, "PlanStep")
      .readwrite("object", &PlanStep::object, "index into Problem.object_names")
      .readwrite("grasp", &PlanStep::grasp, "TCP pose in the object's frame")
      .readwrite("transit", &PlanStep::transit, "joint waypoints, empty hand")
      .readwrite("transfer", &PlanStep::transfer, "joint waypoints, holding the object");

  py::class_<TrajectoryPoint> point(
      m, "TrajectoryPoint",
      "A point of a timed motion: from it to the next point the joints move at its constant "
      "acceleration.");
  point.def(py::init<>());
  Fields<TrajectoryPoint>(point, "TrajectoryPoint")
      .readwrite("time", &TrajectoryPoint::time, "s from the start of the plan")
      .readwrite("position", &TrajectoryPoint::position, "rad")
      .readwrite("velocity", &TrajectoryPoint::velocity, "rad/s")
      .readwrite("acceleration", &TrajectoryPoint::acceleration, "rad/s^2, until the next point");
  py::class_<GripperEvent> gripper(m, "GripperEvent",
                                   "The gripper closing or opening, the arm standing still.");
  gripper.def(py::init<>());
  Fields<GripperEvent>(gripper, "GripperEvent")
      .readwrite("start", &GripperEvent::start, "s")
      .readwrite("end", &GripperEvent::end, "s")
      .readwrite("width", &GripperEvent::width, "m, the opening at the end");
  py::class_<StepTiming> timing(m, "StepTiming",
                                "The timing of one step: transit, close, transfer, open.");
  timing.def(py::init<>());
  Fields<StepTiming>(timing, "StepTiming")
      .readwrite("transit", &StepTiming::transit, "list of TrajectoryPoint")
      .readwrite("close", &StepTiming::close)
      .readwrite("transfer", &StepTiming::transfer, "list of TrajectoryPoint")
      .readwrite("open", &StepTiming::open);

  py::class_<Plan> plan(
      m, "Plan",
      "A rearrangement plan (docs/formats.md, plan file): arrangements[k] is the world before "
      "steps[k]. Lists are copies: assign a whole list to change one.");
  plan.def(py::init<>())
      .def_static("load", &loadPlan, "path"_a, "problem"_a, "Reads a plan file (JSON).")
      .def_static(
          "from_json",
          [](const std::string& text, const Problem& problem, const std::string& file) {
            return parsePlan(text, file, problem);
          },
          "text"_a, "problem"_a, "file"_a = "<string>",
          "Parses plan JSON; `file` names it in error messages.")
      .def(
          "save",
          [](const Plan& plan, const std::string& path, const Problem& problem) {
            savePlan(plan, problem, path);
          },
          "path"_a, "problem"_a, "Writes the plan file (JSON), atomically.")
      .def(
          "to_json",
          [](const Plan& plan, const Problem& problem) { return planToJson(plan, problem); },
          "problem"_a, "The plan file's text.")
      .def("__repr__", [](const Plan& p) {
        return "<sast.Plan of '" + p.problem + "': " + std::to_string(p.steps.size()) + " steps" +
               (p.solved ? "" : ", unsolved") + ">";
      });
  Fields<Plan>(plan, "Plan")
      .readwrite("problem", &Plan::problem, "the problem's name")
      .readwrite("solved", &Plan::solved)
      .readwrite("seed", &Plan::seed)
      .readwrite("joint_names", &Plan::joint_names, "the order of every joint vector's values")
      .readwrite("stats", &Plan::stats)
      .readwrite("arrangements", &Plan::arrangements)
      .readwrite("steps", &Plan::steps)
      .readwrite("sast_version", &Plan::sast_version,
                 "the sast version that made the plan (\"\": its file did not say)")
      .readwrite("parameters", &Plan::parameters,
                 "every parameter of the run, as (dotted key, value) pairs")
      .readwrite("timing", &Plan::timing,
                 "one StepTiming per step (time_plan()), or empty: an untimed plan");
  plan.def_property_readonly(
      "duration", [](const Plan& p) { return duration(p.timing); },
      "s: when the timed plan's last event ends (0 untimed)");
  plan.def("record_parameters", &recordParameters, "values"_a,
           "Sets (dotted key, value) pairs in `parameters` (run_parameters()): a key already "
           "there gets the new value, the others are appended.");
}

void bindTiming(py::module_& m) {
  Params<TimingParams>(m, "TimingParams",
                       "How time_plan() times a plan (`sast plan` / `sast trajectory` flags).");
  m.def(
      "time_plan",
      [](const Problem& problem, const Plan& plan, const TimingParams& params,
         const py::kwargs& kw) {
        return timePlan(problem, plan, Params<TimingParams>::with(params, kw));
      },
      "problem"_a, "plan"_a, "params"_a = TimingParams{},
      "The plan's timing (a list of StepTiming for Plan.timing): time-optimal along its exact "
      "paths within the robot's joint velocity and acceleration limits (docs/motion.md).");
  Params<TrajectoryExportParams>(m, "TrajectoryExportParams",
                                 "How a timed plan's trajectory is exported.");
  // As `sast trajectory`: an untimed plan is timed first (TimingParams), for which the
  // problem is needed.
  const auto timed = [](const Plan& plan, const Problem* problem, const TimingParams& timing,
                        const char* fn) {
    if (!plan.timing.empty()) return plan;
    if (!problem)
      throw InputError(std::string(fn) +
                       ": the plan is untimed: pass problem= to time it (time_plan()), as `sast "
                       "trajectory` does");
    return timedPlan(*problem, plan, timing);
  };
  m.def(
      "trajectory_to_ros",
      [timed](const Plan& plan, bool json, const TrajectoryExportParams& params,
              const Problem* problem, const TimingParams& timing, const py::kwargs& kw) {
        return trajectoryToRos(timed(plan, problem, timing, "trajectory_to_ros"), json,
                               Params<TrajectoryExportParams>::with(params, kw));
      },
      "plan"_a, "json"_a = false, "params"_a = TrajectoryExportParams{}, "problem"_a = nullptr,
      "timing"_a = TimingParams{},
      "The timed plan as a ROS 2 trajectory_msgs/JointTrajectory, YAML or JSON text "
      "(`sast trajectory`); an untimed plan is timed first with `timing`, as `sast trajectory` "
      "does, which needs its `problem`.");
  m.def(
      "trajectory_to_csv",
      [timed](const Plan& plan, const TrajectoryExportParams& params, const Problem* problem,
              const TimingParams& timing, const py::kwargs& kw) {
        return trajectoryToCsv(timed(plan, problem, timing, "trajectory_to_csv"),
                               Params<TrajectoryExportParams>::with(params, kw));
      },
      "plan"_a, "params"_a = TrajectoryExportParams{}, "problem"_a = nullptr,
      "timing"_a = TimingParams{},
      "The timed plan as CSV text (`sast trajectory --format csv`); an untimed plan is timed "
      "first, as by trajectory_to_ros().");
}

void bindPlanner(py::module_& m) {
  py::enum_<SampleOrientation>(m, "SampleOrientation",
                               "How SampleArrangement draws object orientations.")
      .value("Uniform", SampleOrientation::Uniform,
             "the paper's: uniform over SO(3) (`--uniform-orientations`)")
      .value("Resting", SampleOrientation::Resting,
             "resting poses (start/goal ones preferred, a share uniform), turned about the "
             "vertical (the default)");

  py::enum_<CollisionModel>(m, "CollisionModel",
                            "The geometry of the motion planner's state checks.")
      .value("Capsules", CollisionModel::Capsules,
             "a conservative capsule model of the built-in Panda (the default; URDF arms: Exact)")
      .value("Exact", CollisionModel::Exact,
             "the robot's own collision shapes through FCL (`--exact-checks`)");

  Params<RobotParams>(m, "RobotParams", "IK and grasp tuning of the robot (docs/robot.md).");

  Params<MotionParams>(m, "MotionParams", "Parameters of the motion planner (docs/motion.md).");

  Params<SamplerParams>(m, "SamplerParams", "Parameters of SampleArrangement.");

  Params<SastParams>(m, "SastParams",
                     "Parameters of a SAST run (`sast plan`); Stable() itself is the problem's "
                     "`physics:` block.");

  py::enum_<SastStatus>(m, "SastStatus", "How a run ended.")
      .value("Solved", SastStatus::Solved)
      .value("Timeout", SastStatus::Timeout)
      .value("InvalidStart", SastStatus::InvalidStart)
      .value("InvalidGoal", SastStatus::InvalidGoal)
      .value("Interrupted", SastStatus::Interrupted)
      .value("MotionsInfeasible", SastStatus::MotionsInfeasible);

  py::class_<SastProfile> profile(
      m, "SastProfile", "Where the time of a run went (s) and how the object moves fared.");
  profile.def("__str__", &profileSummary, "The one line `sast plan` prints after `profile:`.");
  Fields<SastProfile>(profile, "SastProfile")
      .readonly("sample_wait", &SastProfile::sample_wait)
      .readonly("nearest", &SastProfile::nearest)
      .readonly("collision", &SastProfile::collision)
      .readonly("stability", &SastProfile::stability)
      .readonly("grasps", &SastProfile::grasps)
      .readonly("motion", &SastProfile::motion)
      .readonly("stability_checks", &SastProfile::stability_checks)
      .readonly("stability_reused", &SastProfile::stability_reused)
      .readonly("samples", &SastProfile::samples)
      .readonly("sample_rounds", &SastProfile::sample_rounds)
      .readonly("search_rounds", &SastProfile::search_rounds)
      .readonly("extends", &SastProfile::extends)
      .readonly("moves", &SastProfile::moves)
      .readonly("collisions", &SastProfile::collisions)
      .readonly("unstable", &SastProfile::unstable)
      .readonly("no_grasp", &SastProfile::no_grasp)
      .readonly("no_ik", &SastProfile::no_ik)
      .readonly("no_straight", &SastProfile::no_straight)
      .readonly("no_motion", &SastProfile::no_motion)
      .readonly("edges", &SastProfile::edges);

  py::class_<SastProgress> progress(m, "SastProgress", "Progress of a running search.");
  Fields<SastProgress>(progress, "SastProgress")
      .readonly("elapsed", &SastProgress::elapsed, "s since solve() started")
      .readonly("start_tree", &SastProgress::start_tree)
      .readonly("goal_tree", &SastProgress::goal_tree);

  py::enum_<MotionStatus>(m, "MotionStatus", "Why a motion query gave no result.")
      .value("Ok", MotionStatus::Ok)
      .value("OutOfLimits", MotionStatus::OutOfLimits)
      .value("StartInCollision", MotionStatus::StartInCollision)
      .value("GoalInCollision", MotionStatus::GoalInCollision)
      .value("Timeout", MotionStatus::Timeout)
      .value("NoGrasp", MotionStatus::NoGrasp)
      .value("Unreachable", MotionStatus::Unreachable)
      .value("GraspInCollision", MotionStatus::GraspInCollision)
      .value("StraightInfeasible", MotionStatus::StraightInfeasible)
      .value("PlannerError", MotionStatus::PlannerError)
      .value("Stopped", MotionStatus::Stopped);
  py::enum_<StraightSegment>(m, "StraightSegment", "The straight segment a motion failed on.")
      .value("None_", StraightSegment::None)
      .value("Approach", StraightSegment::Approach)
      .value("Retreat", StraightSegment::Retreat)
      .value("Lift", StraightSegment::Lift)
      .value("Descent", StraightSegment::Descent);
  py::enum_<StraightCause>(m, "StraightCause", "Why a straight segment failed.")
      .value("None_", StraightCause::None)
      .value("NoIk", StraightCause::NoIk)
      .value("JointLimits", StraightCause::JointLimits)
      .value("IkJump", StraightCause::IkJump)
      .value("OffTheLine", StraightCause::OffTheLine)
      .value("Collision", StraightCause::Collision);
  py::class_<MotionFailure> motion_failure(m, "MotionFailure",
                                           "The outcome of a failed motion query.");
  Fields<MotionFailure>(motion_failure, "MotionFailure")
      .readonly("status", &MotionFailure::status)
      .readonly("reason", &MotionFailure::reason, "one line")
      .readonly("segment", &MotionFailure::segment, "StraightInfeasible: which segment")
      .readonly("cause", &MotionFailure::cause, "StraightInfeasible: why");
  py::enum_<SastCheck>(m, "SastCheck", "The check or query a run that is not Solved failed on.")
      .value("None_", SastCheck::None)
      .value("Collision", SastCheck::Collision)
      .value("Stability", SastCheck::Stability)
      .value("JointLimits", SastCheck::JointLimits)
      .value("Transit", SastCheck::Transit)
      .value("Transfer", SastCheck::Transfer);
  py::class_<SastFailure> failure(
      m, "SastFailure", "Why a run is not Solved, as values (SastResult.reason in words).");
  Fields<SastFailure>(failure, "SastFailure")
      .readonly("check", &SastFailure::check)
      .readonly("step", &SastFailure::step, "Transit / Transfer: the plan step (from 0)")
      .readonly("objects", &SastFailure::objects, "the bodies or object involved")
      .readonly("amount", &SastFailure::amount, "m: collision depth or displacement")
      .readonly("motion", &SastFailure::motion, "Transit / Transfer: the motion planner's failure");

  py::class_<SastResult> result(m, "SastResult", "The outcome of Sast.solve().");
  Fields<SastResult>(result, "SastResult")
      .readonly("status", &SastResult::status)
      .readonly("reason", &SastResult::reason, "why it is not Solved (empty when Solved)")
      .readonly("failure", &SastResult::failure, "the same as values (SastFailure)")
      .readonly("plan", &SastResult::plan,
                "complete when Solved; its stats are filled in every case")
      .readonly("profile", &SastResult::profile);
  result.def("__repr__", [](const SastResult& r) {
    return std::string("<sast.SastResult ") + statusName(r.status) +
           (r.reason.empty() ? "" : ": " + r.reason) + ">";
  });

  py::class_<Sast>(m, "Sast",
                   "The SAST planner (Algorithms 1-3) for one problem: Sast(problem, params) or "
                   "Sast(problem, seed=2, time_limit=30, ...) with SastParams' fields.")
      .def(py::init([](const Problem& problem, const SastParams& params, const py::kwargs& kw) {
             return std::make_unique<Sast>(problem, Params<SastParams>::with(params, kw));
           }),
           "problem"_a, "params"_a = SastParams{})
      .def(
          "solve",
          [](Sast& self, const std::optional<py::function>& progress) {
            const OneCallAtATime busy(&self, "Sast.solve()");
            Sast::ProgressFn report;
            std::optional<py::error_already_set> raised;
            SastResult result = interruptible([&](std::atomic<bool>& stop) {
              if (progress) {
                report = [&](const SastProgress& p) {
                  const py::gil_scoped_acquire gil;
                  if (raised) return;
                  try {
                    (*progress)(p);
                  } catch (py::error_already_set& e) {
                    raised = std::move(e);
                    stop = true;
                  }
                };
              }
              return self.solve(&stop, report);
            });
            if (raised) throw std::move(*raised);
            return result;
          },
          "progress"_a = py::none(),
          "Runs the search until a plan is found or the time limit passes (a SastResult, "
          "whatever the outcome). `progress(SastProgress)` is called as the trees grow; "
          "an exception it raises stops the search and is raised here. Ctrl-C stops the "
          "search and raises KeyboardInterrupt.");

  Params<SimplifyParams>(m, "SimplifyParams", "Parameters of plan simplification.");

  py::class_<SimplifyReport> report(m, "SimplifyReport",
                                    "What a simplification did and where its time went.");
  report.def("__str__", &simplifySummary, "The one line `sast plan` prints after `profile:`.");
  Fields<SimplifyReport>(report, "SimplifyReport")
      .readonly("time", &SimplifyReport::time)
      .readonly("tried", &SimplifyReport::tried)
      .readonly("kept", &SimplifyReport::kept)
      .readonly("collide", &SimplifyReport::collide)
      .readonly("unstable", &SimplifyReport::unstable)
      .readonly("no_motion", &SimplifyReport::no_motion)
      .readonly("collision_time", &SimplifyReport::collision_time)
      .readonly("stability_time", &SimplifyReport::stability_time)
      .readonly("motion_time", &SimplifyReport::motion_time)
      .readonly("stability_checks", &SimplifyReport::stability_checks)
      .readonly("stability_steps", &SimplifyReport::stability_steps)
      .readonly("memo_hits", &SimplifyReport::memo_hits)
      .readonly("motion_plans", &SimplifyReport::motion_plans)
      .readonly("reused_steps", &SimplifyReport::reused_steps)
      .readonly("aside_draws", &SimplifyReport::aside_draws)
      .readonly("aside_tried", &SimplifyReport::aside_tried)
      .readonly("aside_kept", &SimplifyReport::aside_kept)
      .readonly("stopped", &SimplifyReport::stopped);

  py::class_<PlanSimplifier>(m, "PlanSimplifier",
                             "Shortens solved plans (the paper's solution simplification).")
      .def(py::init([](const Problem& problem, const SimplifyParams& params, const py::kwargs& kw) {
             return std::make_unique<PlanSimplifier>(problem,
                                                     Params<SimplifyParams>::with(params, kw));
           }),
           "problem"_a, "params"_a = SimplifyParams{})
      .def(
          "simplify",
          [](PlanSimplifier& self, const Plan& plan, std::uint64_t seed) {
            const OneCallAtATime busy(&self, "PlanSimplifier.simplify()");
            return interruptible([&](std::atomic<bool>& stop) {
              SimplifyReport report;
              Plan shorter = self.simplify(plan, seed, &report, &stop);
              return std::make_pair(std::move(shorter), report);
            });
          },
          "plan"_a, "seed"_a = 1,
          "(simplified plan, SimplifyReport); `seed` seeds the grasp sampling. Ctrl-C stops "
          "it and raises KeyboardInterrupt.");
}

void bindValidate(py::module_& m) {
  Params<ValidateParams>(m, "ValidateParams",
                         "Tolerances and resolutions of validate(), each a `sast validate` flag.");

  py::enum_<Check>(m, "Check", "The check that found a plan invalid.")
      .value("None_", Check::None)
      .value("JointNames", Check::JointNames)
      .value("Start", Check::Start)
      .value("Goal", Check::Goal)
      .value("ArrangementCollision", Check::ArrangementCollision)
      .value("ArrangementStability", Check::ArrangementStability)
      .value("StepObjects", Check::StepObjects)
      .value("JointLimits", Check::JointLimits)
      .value("Continuity", Check::Continuity)
      .value("PathCollision", Check::PathCollision)
      .value("Grasp", Check::Grasp)
      .value("Timing", Check::Timing)
      .value("Execution", Check::Execution)
      .value("Interrupted", Check::Interrupted, "not a verdict: stopped before the checks ended");

  py::enum_<Phase>(m, "Phase", "A phase of a step.")
      .value("None_", Phase::None)
      .value("Transit", Phase::Transit)
      .value("Transfer", Phase::Transfer);

  py::class_<ValidationResult> verdict(m, "ValidationResult",
                                       "The validator's verdict: valid, or where and why the "
                                       "first check failed (-1: not concerned). True when valid.");
  Fields<ValidationResult>(verdict, "ValidationResult")
      .readonly("valid", &ValidationResult::valid)
      .readonly("check", &ValidationResult::check)
      .readonly("arrangement", &ValidationResult::arrangement)
      .readonly("step", &ValidationResult::step)
      .readonly("phase", &ValidationResult::phase)
      .readonly("waypoint", &ValidationResult::waypoint)
      .readonly("object", &ValidationResult::object)
      .readonly("amount", &ValidationResult::amount,
                "how far off: displacement, distance or angle, joint value")
      .readonly("message", &ValidationResult::message,
                "one line, as `sast validate` prints it after `invalid: `");
  verdict
      .def_property_readonly(
          "check_name", [](const ValidationResult& r) { return checkName(r.check); },
          "the check's name as `sast validate` prints it (\"path collision\")")
      .def("__bool__", [](const ValidationResult& r) { return r.valid; })
      .def("__repr__", [](const ValidationResult& r) {
        return r.valid ? std::string("<sast.ValidationResult valid>")
                       : "<sast.ValidationResult invalid: " + r.message + ">";
      });

  m.def(
      "validate",
      [](const Problem& problem, const Plan& plan, const ValidateParams& params,
         const py::kwargs& kw) {
        const ValidateParams p = Params<ValidateParams>::with(params, kw);
        return interruptible(
            [&](std::atomic<bool>& stop) { return validatePlan(problem, plan, p, &stop); });
      },
      "problem"_a, "plan"_a, "params"_a = ValidateParams{},
      "Checks `plan` independently of the planner (`sast validate`), with ValidateParams or "
      "its fields as keywords. Ctrl-C stops it and raises KeyboardInterrupt.");
}

void bindCheck(py::module_& m) {
  py::class_<CollisionReport> collision(m, "CollisionReport", "The deepest colliding pair.");
  Fields<CollisionReport>(collision, "CollisionReport")
      .readonly("a", &CollisionReport::a, "a body's name (object or obstacle)")
      .readonly("b", &CollisionReport::b, "the other body's name")
      .readonly("depth", &CollisionReport::depth, "m, penetration");
  py::class_<StabilityReport> moved(m, "StabilityReport",
                                    "The object that moved most in a stability check.");
  Fields<StabilityReport>(moved, "StabilityReport")
      .readonly("object", &StabilityReport::object, "index into Problem.object_names; -1: none")
      .readonly("displacement", &StabilityReport::displacement, "m");

  py::class_<ArrangementVerdict> arrangement(
      m, "ArrangementVerdict",
      "check()'s verdict on one arrangement: collision-free, then (only when it is) stable. "
      "True when valid.");
  Fields<ArrangementVerdict>(arrangement, "ArrangementVerdict")
      .readonly("collision_free", &ArrangementVerdict::collision_free)
      .readonly("collision", &ArrangementVerdict::collision,
                "when not collision_free: the deepest colliding pair (CollisionReport)")
      .readonly("stable", &ArrangementVerdict::stable)
      .readonly("moved", &ArrangementVerdict::moved,
                "when not stable: the object that moved most and how far (StabilityReport)")
      .readonly("tolerance", &ArrangementVerdict::tolerance,
                "m, the problem's physics.displacement_tolerance")
      .readonly("message", &ArrangementVerdict::message,
                "\"valid\" or \"invalid: \" and why, the line `sast check` prints");
  arrangement.def_property_readonly("valid", &ArrangementVerdict::valid)
      .def("__bool__", &ArrangementVerdict::valid)
      .def("__repr__", [](const ArrangementVerdict& v) {
        return "<sast.ArrangementVerdict " + v.message + ">";
      });

  py::class_<PlacementVerdict> placement(
      m, "PlacementVerdict", "check()'s verdict on one object at its start or its goal pose.");
  Fields<PlacementVerdict>(placement, "PlacementVerdict")
      .readonly("inside_workspace", &PlacementVerdict::inside_workspace,
                "its centre within the problem's workspace box")
      .readonly("outside", &PlacementVerdict::outside, "when not inside: which bound it passes (m)")
      .readonly("graspable", &PlacementVerdict::graspable,
                "a grasp with a reachable (IK), collision-free and executable configuration, "
                "as the planner needs")
      .readonly("grasp", &PlacementVerdict::grasp,
                "when graspable: the TCP pose in the object's frame (m)")
      .readonly("approach", &PlacementVerdict::approach,
                "when graspable: \"from above\", \"from the side\" or \"from below\"")
      .readonly("why", &PlacementVerdict::why, "when not graspable: why not");
  py::class_<ObjectVerdict> object(
      m, "ObjectVerdict",
      "check()'s verdict on one object: inside the workspace and, when it moves, graspable at "
      "start and goal. True when valid.");
  Fields<ObjectVerdict>(object, "ObjectVerdict")
      .readonly("name", &ObjectVerdict::name)
      .readonly("moves", &ObjectVerdict::moves, "its goal pose is not its start pose")
      .readonly("grasps", &ObjectVerdict::grasps, "the gripper's grasps of its shape")
      .readonly("start", &ObjectVerdict::start)
      .readonly("goal", &ObjectVerdict::goal)
      .readonly("warnings", &ObjectVerdict::warnings,
                "sizes or a mass that look like millimetres or grams");
  object.def_property_readonly("valid", &ObjectVerdict::valid)
      .def_property_readonly("message", &ObjectVerdict::message,
                             "the line `sast check` prints after the object's name")
      .def("__bool__", &ObjectVerdict::valid)
      .def("__repr__", [](const ObjectVerdict& v) {
        return "<sast.ObjectVerdict " + v.name + " " + v.message() + ">";
      });

  py::class_<ProblemVerdict> problem(m, "ProblemVerdict",
                                     "check()'s verdicts on the start, the goal and each object. "
                                     "True when all are valid.");
  Fields<ProblemVerdict>(problem, "ProblemVerdict")
      .readonly("start", &ProblemVerdict::start)
      .readonly("goal", &ProblemVerdict::goal)
      .readonly("objects", &ProblemVerdict::objects, "one ObjectVerdict per object");
  problem.def_property_readonly("valid", &ProblemVerdict::valid)
      .def("__bool__", &ProblemVerdict::valid)
      .def("__repr__", [](const ProblemVerdict& v) {
        return "<sast.ProblemVerdict start " + v.start.message + ", goal " + v.goal.message + ">";
      });

  m.def("check", &checkProblem, "problem"_a, py::call_guard<py::gil_scoped_release>(),
        "`sast check`: whether the problem could be solved (a ProblemVerdict): the start and "
        "goal arrangements collision-free and stable, each judged on a thread of its own, and "
        "each object inside the workspace and graspable at start and goal; without the GIL "
        "(Ctrl-C takes effect when the check returns).");
  m.def(
      "check_arrangement",
      [](const Problem& problem, const Arrangement& a) {
        problem.requireArrangement(a, "arrangement");  // DART and ODE abort on 1e300
        return checkArrangement(problem, a);
      },
      "problem"_a, "arrangement"_a, py::call_guard<py::gil_scoped_release>(),
      "check()'s verdict on any arrangement of the problem's objects (a pose per object).");
}

void bindLog(py::module_& m) {
  // The library logs through spdlog's default logger; spdlog's own writes to stdout, so the
  // module's messages go to stderr instead, as those of the `sast` command (unless an
  // application installed a logger of its own before importing the module).
  sast::logToStderr();
  m.def(
      "set_log_level",
      [](const std::string& name) {
        for (int l = spdlog::level::trace; l < spdlog::level::n_levels; ++l) {
          const auto level = static_cast<spdlog::level::level_enum>(l);
          if (name == levelName(level)) return spdlog::set_level(level);
        }
        throw py::value_error("set_log_level: unknown level '" + name + "' (expected one of " +
                              logLevelNames() + ")");
      },
      "level"_a,
      "How much the library logs on stderr (spdlog's levels): \"trace\" (everything OMPL "
      "says, as `sast -vv`), \"debug\" (sast's details, DART's and OMPL's warnings and errors: "
      "`sast -v`), \"info\" (the default), \"warning\" (`sast -q`), \"error\", "
      "\"critical\" or \"off\". ValueError for any other name.");
  m.def(
      "log_level", [] { return levelName(spdlog::get_level()); },
      "The level set_log_level() set (\"info\" unless changed).");
}

void bindView(py::module_& m) {
  Params<HtmlViewParams>(m, "HtmlViewParams", "How the HTML replay samples a plan's motions.");
  m.def("html_view_available", &htmlViewAvailable,
        "False in a build without the viewer (-DSAST_WITH_VIEWER=OFF): html_view() and "
        "save_html_view() then raise InputError.");
  m.def(
      "html_view",
      [](const Problem& problem, const Plan* plan, const HtmlViewParams& params) {
        return htmlView(problem, plan, params);
      },
      "problem"_a, "plan"_a = nullptr, "params"_a = HtmlViewParams{},
      "The self-contained HTML replay (`sast view`) of `plan`, or of the start and goal.");
  m.def(
      "save_html_view",
      [](const std::string& path, const Problem& problem, const Plan* plan,
         const HtmlViewParams& params) { saveHtmlView(problem, plan, path, params); },
      "path"_a, "problem"_a, "plan"_a = nullptr, "params"_a = HtmlViewParams{},
      "Writes html_view() to `path`, atomically.");
  m.def(
      "scene_json",
      [](const Problem& problem, const Plan* plan, const HtmlViewParams& params) {
        return sceneJson(problem, plan, params);
      },
      "problem"_a, "plan"_a = nullptr, "params"_a = HtmlViewParams{},
      "The viewer's scene data (JSON text, format sast-view/1).");
}

void bindParameters(py::module_& m) {
  const char* doc =
      "The plan file's `parameters` of a run with these parameters: (dotted key, value) pairs, "
      "the keys these structs' keywords as they nest (\"motion.resolution\"; SimplifyParams' "
      "under \"simplify.\", TimingParams' under \"timing.\"), enumerations by name in lower "
      "case (\"resting\"); not the seed. Sast.solve() and PlanSimplifier.simplify() record "
      "theirs in the plan; after time_plan(), plan.record_parameters(run_parameters(timing)).";
  m.def("run_parameters", py::overload_cast<const SastParams&>(&runParameters), "params"_a, doc);
  m.def("run_parameters", py::overload_cast<const SimplifyParams&>(&runParameters), "params"_a);
  m.def("run_parameters", py::overload_cast<const TimingParams&>(&runParameters), "params"_a);
}

}  // namespace
}  // namespace sast

PYBIND11_MODULE(_sast, m) {
  m.doc() =
      "sast: Stable Arrangement Search Trees, object rearrangement planning with an embedded "
      "physics simulator (docs/python.md).";
  m.attr("__version__") = SAST_VERSION;
  // Bad input (files, values) raises InputError with the message `sast` prints after "error: ".
  py::register_exception<sast::InputError>(m, "InputError", PyExc_ValueError);
  sast::bindData(m);
  sast::bindTiming(m);
  sast::bindPlanner(m);
  sast::bindValidate(m);
  sast::bindView(m);
  sast::bindParameters(m);
  sast::bindCheck(m);
  sast::bindLog(m);
}
