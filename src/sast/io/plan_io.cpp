// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/plan_io.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <variant>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/io/file_io.h"

namespace sast {
namespace {

using Json = nlohmann::ordered_json;

/// The format written; kFormat1's files (without the optional keys added since) are read too.
constexpr const char* kFormat = "sast-plan/1.1";
constexpr const char* kFormat1 = "sast-plan/1";

/// How deep objects and arrays may nest in a plan file: the format needs 5 levels.
constexpr int kMaxDepth = 32;

// ---- writing ----

Json poseJson(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  const Eigen::Vector3d t = p.translation();
  return Json{{"xyz", {t.x(), t.y(), t.z()}}, {"quat", {q.x(), q.y(), q.z(), q.w()}}};
}

std::vector<double> values(const JointVector& q) { return {q.data(), q.data() + q.size()}; }

Json pathJson(const JointPath& path) {
  Json j = Json::array();
  for (const JointVector& q : path) j.push_back(values(q));
  return j;
}

Json timedPathJson(const TimedPath& path) {
  Json j = Json::array();
  for (const TrajectoryPoint& p : path)
    j.push_back(Json{{"t", p.time},
                     {"q", values(p.position)},
                     {"v", values(p.velocity)},
                     {"a", values(p.acceleration)}});
  return j;
}

Json gripperJson(const GripperEvent& e) {
  return Json{{"start", e.start}, {"end", e.end}, {"width", e.width}};
}

Json timingJson(const std::vector<StepTiming>& timing) {
  Json j = Json::array();
  for (const StepTiming& s : timing)
    j.push_back(Json{{"transit", timedPathJson(s.transit)},
                     {"close", gripperJson(s.close)},
                     {"transfer", timedPathJson(s.transfer)},
                     {"open", gripperJson(s.open)}});
  return j;
}

Json parametersJson(const RunParameters& parameters) {
  Json j = Json::object();
  for (const auto& [key, value] : parameters)
    std::visit([&, &key = key](const auto& v) { j[key] = v; }, value);
  return j;
}

/// Appends `j` to `out`, on one line when that fits in 100 columns or it is an array of numbers
/// (a joint vector, a pose's xyz or quat), else one member per line.
void emit(const Json& j, int indent, std::string& out) {
  const std::string flat = j.dump();
  const bool numbers =
      j.is_array() && std::all_of(j.begin(), j.end(), [](const Json& e) { return e.is_number(); });
  if (!j.is_structured() || j.empty() || numbers || indent + flat.size() <= 100) {
    out += flat;
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += j.is_object() ? "{\n" : "[\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) out += ",\n";
    first = false;
    out += pad;
    if (j.is_object()) out += Json(it.key()).dump() + ": ";
    emit(it.value(), indent + 2, out);
  }
  out += "\n" + std::string(indent, ' ') + (j.is_object() ? "}" : "]");
}

// ---- reading ----

/// Strict reader over a JSON value: every accessor knows its key path for error messages.
class Reader {
 public:
  Reader(const Json& node, std::string path) : node_(node), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError((path_.empty() ? std::string("(top level)") : path_) + ": " + what);
  }

  /// Requires an object whose keys are exactly `keys`, besides any of `optional`.
  void requireKeys(std::initializer_list<const char*> keys,
                   std::initializer_list<const char*> optional = {}) const {
    if (!node_.is_object()) fail("expected an object");
    std::set<std::string> ok(keys.begin(), keys.end());
    ok.insert(optional.begin(), optional.end());
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (!ok.count(it.key())) child(it.key()).fail("unknown key");
    for (const char* key : keys)
      if (!node_.contains(key)) throw InputError(keyPath(key) + ": missing required key");
  }

  /// The path of member `key` (which need not exist).
  std::string keyPath(const std::string& key) const {
    return path_.empty() ? printable(key) : path_ + "." + printable(key);
  }
  Reader child(const std::string& key) const { return Reader(node_.at(key), keyPath(key)); }
  /// The elements of an array.
  std::vector<Reader> elements() const {
    if (!node_.is_array()) fail("expected an array");
    std::vector<Reader> v;
    for (std::size_t i = 0; i < node_.size(); ++i)
      v.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]");
    return v;
  }

  double number() const {
    if (!node_.is_number()) fail("expected a number");  // the parser rejects NaN and overflow
    return node_.get<double>();
  }
  std::uint64_t count() const {
    if (!node_.is_number_unsigned()) fail("expected a non-negative integer");
    return node_.get<std::uint64_t>();
  }
  /// A count that fits an int.
  int smallCount() const {
    const std::uint64_t n = count();
    if (n > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      fail("must be at most " + std::to_string(std::numeric_limits<int>::max()));
    return static_cast<int>(n);
  }
  bool boolean() const {
    if (!node_.is_boolean()) fail("expected true or false");
    return node_.get<bool>();
  }
  std::string string() const {
    if (!node_.is_string()) fail("expected a string");
    return node_.get<std::string>();
  }
  std::vector<double> numbers(std::size_t n) const {
    std::vector<double> v;
    for (const Reader& e : elements()) v.push_back(e.number());
    if (v.size() != n)
      fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
    return v;
  }
  /// A number that is not negative (times, widths).
  double nonNegative() const {
    const double v = number();
    if (!(v >= 0)) fail("must not be negative");
    return v;
  }
  bool has(const char* key) const { return node_.contains(key); }
  const Json& node() const { return node_; }

 private:
  const Json& node_;
  std::string path_;
};

Pose readPose(const Reader& r) {
  r.requireKeys({"xyz", "quat"});
  const std::vector<double> t = r.child("xyz").numbers(3);
  for (const double v : t)
    if (const std::string e = rangeError(v, -limits::kMaxCoordinate, limits::kMaxCoordinate, " m");
        !e.empty())
      r.child("xyz").fail(e);
  const std::vector<double> q = r.child("quat").numbers(4);
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
  if (const std::string e = quaternionError(quat); !e.empty()) r.child("quat").fail(e);
  return poseFromXyzQuat({t[0], t[1], t[2]}, quat);
}

/// Index of the object called `name` in `problem`; fails at `r` when there is none.
int objectIndex(const Reader& r, const Problem& problem, const std::string& name) {
  const int i = problem.objectIndex(name);
  if (i < 0) r.fail("no object named '" + printable(name) + "' in the problem");
  return i;
}

Arrangement readArrangement(const Reader& r, const Problem& problem) {
  if (!r.node().is_object()) r.fail("expected an object of poses keyed by object name");
  Arrangement a(problem.objects().size(), Pose::Identity());
  for (auto it = r.node().begin(); it != r.node().end(); ++it) {
    const Reader pose = r.child(it.key());
    a[objectIndex(pose, problem, it.key())] = readPose(pose);
  }
  for (const Object& o : problem.objects())
    if (!r.node().contains(o.name)) throw InputError(r.keyPath(o.name) + ": object has no pose");
  return a;
}

JointVector readJoints(const Reader& r, std::size_t dof, double bound);

JointPath readPath(const Reader& r, std::size_t dof) {
  JointPath path;
  for (const Reader& w : r.elements()) path.push_back(readJoints(w, dof, limits::kMaxJointValue));
  return path;
}

JointVector readJoints(const Reader& r, std::size_t dof, double bound) {
  const std::vector<double> q = r.numbers(dof);
  for (const double v : q)
    if (const std::string e = rangeError(v, -bound, bound); !e.empty()) r.fail(e);
  return Eigen::Map<const Eigen::VectorXd>(q.data(), q.size());
}

/// Bounds of a timed point's values: far beyond any robot's, small enough to stay finite when
/// integrated over the longest plan.
constexpr double kMaxTime = 1e9;          ///< s
constexpr double kMaxVelocity = 1e3;      ///< rad/s
constexpr double kMaxAcceleration = 1e6;  ///< rad/s^2

TimedPath readTimedPath(const Reader& r, std::size_t dof) {
  TimedPath path;
  for (const Reader& p : r.elements()) {
    p.requireKeys({"t", "q", "v", "a"});
    TrajectoryPoint point;
    point.time = p.child("t").nonNegative();
    if (point.time > kMaxTime)
      p.child("t").fail("must be at most " + formatNumber(kMaxTime) + " s");
    point.position = readJoints(p.child("q"), dof, limits::kMaxJointValue);
    point.velocity = readJoints(p.child("v"), dof, kMaxVelocity);
    point.acceleration = readJoints(p.child("a"), dof, kMaxAcceleration);
    path.push_back(std::move(point));
  }
  if (path.empty()) r.fail("expected at least one point");
  return path;
}

GripperEvent readGripper(const Reader& r) {
  r.requireKeys({"start", "end", "width"});
  GripperEvent e;
  e.start = r.child("start").nonNegative();
  e.end = r.child("end").nonNegative();
  e.width = r.child("width").nonNegative();
  for (const char* key : {"start", "end"})
    if (r.child(key).number() > kMaxTime)
      r.child(key).fail("must be at most " + formatNumber(kMaxTime) + " s");
  if (e.width > limits::kMaxGripper)
    r.child("width").fail("must be at most " + formatNumber(limits::kMaxGripper) + " m");
  return e;
}

StepTiming readStepTiming(const Reader& r, std::size_t dof) {
  r.requireKeys({"transit", "close", "transfer", "open"});
  return {readTimedPath(r.child("transit"), dof), readGripper(r.child("close")),
          readTimedPath(r.child("transfer"), dof), readGripper(r.child("open"))};
}

/// Integers (written without a fraction or exponent) that fit std::int64_t as integers, other
/// numbers as real numbers: what was written reads back as it was.
RunParameters readParameters(const Reader& r) {
  if (!r.node().is_object()) r.fail("expected an object of parameter values by name");
  RunParameters parameters;
  for (auto it = r.node().begin(); it != r.node().end(); ++it) {
    const Reader v = r.child(it.key());
    const Json& n = v.node();
    if (n.is_boolean())
      parameters.emplace_back(it.key(), v.boolean());
    else if (n.is_number_integer() &&
             !(n.is_number_unsigned() &&
               n.get<std::uint64_t>() >
                   static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())))
      parameters.emplace_back(it.key(), n.get<std::int64_t>());
    else if (n.is_number())
      parameters.emplace_back(it.key(), v.number());
    else if (n.is_string())
      parameters.emplace_back(it.key(), v.string());
    else
      v.fail("expected a number, true, false or a string");
  }
  return parameters;
}

PlanStats readStats(const Reader& r) {
  r.requireKeys({"solve_time", "simplify_time", "raw_length", "length", "nodes", "stability_checks",
                 "motion_plans"});
  PlanStats s;
  s.solve_time = r.child("solve_time").number();
  s.simplify_time = r.child("simplify_time").number();
  for (const char* key : {"solve_time", "simplify_time"})
    if (!(r.child(key).number() >= 0)) r.child(key).fail("must not be negative");
  s.raw_length = r.child("raw_length").smallCount();
  s.length = r.child("length").smallCount();
  s.nodes = r.child("nodes").smallCount();
  s.stability_checks = r.child("stability_checks").count();
  s.motion_plans = r.child("motion_plans").count();
  return s;
}

Plan readPlan(const Reader& r, const Problem& problem) {
  if (!r.node().is_object()) r.fail("expected an object");
  if (!r.has("format")) throw InputError(r.keyPath("format") + ": missing required key");
  const std::string format = r.child("format").string();
  if (format != kFormat && format != kFormat1)
    r.child("format").fail("unsupported format '" + printable(format) + "' (expected " + kFormat +
                           " or " + kFormat1 + ")");
  const std::initializer_list<const char*> required = {
      "format", "problem", "solved", "seed", "joint_names", "stats", "arrangements", "steps"};
  if (format == kFormat1)
    r.requireKeys(required);
  else
    r.requireKeys(required, {"sast_version", "parameters", "timing"});
  Plan plan;
  plan.sast_version = r.has("sast_version") ? r.child("sast_version").string() : "";
  if (r.has("parameters")) plan.parameters = readParameters(r.child("parameters"));
  plan.problem = r.child("problem").string();
  plan.solved = r.child("solved").boolean();
  plan.seed = r.child("seed").count();
  const std::size_t dof = problem.robot().start.size();
  const Reader names = r.child("joint_names");
  for (const Reader& n : names.elements()) plan.joint_names.push_back(n.string());
  if (plan.joint_names.size() != dof)
    names.fail("expected " + std::to_string(dof) + " joint names, got " +
               std::to_string(plan.joint_names.size()));
  plan.stats = readStats(r.child("stats"));
  for (const Reader& a : r.child("arrangements").elements())
    plan.arrangements.push_back(readArrangement(a, problem));
  for (const Reader& s : r.child("steps").elements()) {
    s.requireKeys({"object", "grasp", "transit", "transfer"});
    PlanStep step;
    const Reader object = s.child("object");
    step.object = objectIndex(object, problem, object.string());
    step.grasp = readPose(s.child("grasp"));
    step.transit = readPath(s.child("transit"), dof);
    step.transfer = readPath(s.child("transfer"), dof);
    plan.steps.push_back(std::move(step));
  }
  if (plan.arrangements.size() != plan.steps.size() + 1)
    r.child("arrangements")
        .fail("expected one more arrangement than steps (" + std::to_string(plan.steps.size()) +
              " steps), got " + std::to_string(plan.arrangements.size()));
  if (r.has("timing")) {
    const Reader timing = r.child("timing");
    for (const Reader& s : timing.elements()) plan.timing.push_back(readStepTiming(s, dof));
    if (plan.timing.size() != plan.steps.size())
      timing.fail("expected one entry per step (" + std::to_string(plan.steps.size()) +
                  " steps), got " + std::to_string(plan.timing.size()));
  }
  return plan;
}

}  // namespace

std::string planToJson(const Plan& plan, const Problem& problem) {
  const auto objectName = [&](int i) -> const std::string& {
    if (i < 0 || i >= static_cast<int>(problem.objects().size()))
      throw InputError("plan: steps: object index " + std::to_string(i) + " out of range");
    return problem.objects()[i].name;
  };
  Json arrangements = Json::array();
  for (const Arrangement& a : plan.arrangements) {
    if (a.size() != problem.objects().size())
      throw InputError("plan: arrangements: " + std::to_string(a.size()) + " poses for " +
                       std::to_string(problem.objects().size()) + " objects");
    Json poses = Json::object();
    for (std::size_t i = 0; i < a.size(); ++i)
      poses[objectName(static_cast<int>(i))] = poseJson(a[i]);
    arrangements.push_back(std::move(poses));
  }
  Json steps = Json::array();
  for (const PlanStep& s : plan.steps)
    steps.push_back(Json{{"object", objectName(s.object)},
                         {"grasp", poseJson(s.grasp)},
                         {"transit", pathJson(s.transit)},
                         {"transfer", pathJson(s.transfer)}});
  const PlanStats& st = plan.stats;
  Json doc{{"format", kFormat},
           {"problem", plan.problem},
           {"solved", plan.solved},
           {"seed", plan.seed},
           {"joint_names", plan.joint_names},
           {"stats",
            {{"solve_time", st.solve_time},
             {"simplify_time", st.simplify_time},
             {"raw_length", st.raw_length},
             {"length", st.length},
             {"nodes", st.nodes},
             {"stability_checks", st.stability_checks},
             {"motion_plans", st.motion_plans}}},
           {"arrangements", std::move(arrangements)},
           {"steps", std::move(steps)}};
  if (!plan.sast_version.empty()) doc["sast_version"] = plan.sast_version;
  if (!plan.parameters.empty()) doc["parameters"] = parametersJson(plan.parameters);
  if (!plan.timing.empty()) {
    if (plan.timing.size() != plan.steps.size())
      throw InputError("plan: timing: " + std::to_string(plan.timing.size()) + " entries for " +
                       std::to_string(plan.steps.size()) + " steps");
    doc["timing"] = timingJson(plan.timing);
  }
  std::string out;
  emit(doc, 0, out);
  return out + "\n";
}

void savePlan(const Plan& plan, const Problem& problem, const std::string& path) {
  writeFileAtomically(path, planToJson(plan, problem));
}

Plan parsePlan(const std::string& json, const std::string& file, const Problem& problem) {
  Json doc;
  // nlohmann keeps the last of a key given twice; a typo'd duplicate must not pass silently.
  // Deep nesting is bounded too: nothing in the format nests deeper than kMaxDepth, and a
  // document that does could exhaust the stack of the code that walks it.
  std::vector<std::set<std::string>> keys;  // of each object being parsed
  const auto unique_keys = [&](int depth, Json::parse_event_t event, Json& parsed) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) &&
        depth >= kMaxDepth)
      throw InputError(printable(file) + ": (top level): malformed JSON: nested deeper than " +
                       std::to_string(kMaxDepth) + " levels");
    if (event == Json::parse_event_t::object_start) keys.emplace_back();
    if (event == Json::parse_event_t::object_end) keys.pop_back();
    if (event == Json::parse_event_t::key && !keys.back().insert(parsed.get<std::string>()).second)
      throw InputError(printable(file) + ": (top level): malformed JSON: key '" +
                       printable(parsed.get<std::string>()) + "' given twice in one object");
    return true;
  };
  try {
    doc = Json::parse(json, unique_keys);
  } catch (const Json::exception& e) {  // syntax errors, numbers out of range
    throw InputError(printable(file) +
                     ": (top level): malformed JSON: " + printable(e.what(), 200));
  }
  try {
    return readPlan(Reader(doc, ""), problem);
  } catch (const InputError& e) {
    throw InputError(printable(file) + ": " + e.what());
  }
}

Plan loadPlan(const std::string& path, const Problem& problem) {
  const std::string text = readInputFile(path);
  try {
    return parsePlan(text, path, problem);
  } catch (const std::bad_alloc&) {
    throw InputError(printable(path) + ": out of memory loading the plan (" +
                     std::to_string(text.size()) + " bytes)");
  }
}

}  // namespace sast
