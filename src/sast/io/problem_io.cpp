// SPDX-License-Identifier: BSD-3-Clause
#include "sast/io/problem_io.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/io/file_io.h"

namespace sast {
namespace {

namespace fs = std::filesystem;

/// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most
/// U+10FFFF). YAML is Unicode text: a string that is not would not come back the same from the
/// file the problem is written to (the fuzzer found a name with bytes 0xFF).
bool validUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    int extra = 0;
    std::uint32_t cp = 0;
    if (b < 0x80) {
      ++i;
      continue;
    } else if ((b & 0xE0) == 0xC0) {
      extra = 1;
      cp = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      extra = 2;
      cp = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      extra = 3;
      cp = b & 0x07;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= text.size()) return false;  // cut short
    for (int k = 1; k <= extra; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    static constexpr std::uint32_t kLeast[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kLeast[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

/// Strict reader over a YAML node: every accessor knows its key path for error messages.
class Reader {
 public:
  Reader(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError((path_.empty() ? std::string("(top level)") : path_) + ": " + what);
  }

  const std::string& path() const { return path_; }
  bool isMap() const { return node_.IsMap(); }

  void requireMap() const {
    if (!node_.IsMap()) fail("expected a mapping");
  }
  void requireSeq() const {
    if (!node_.IsSequence()) fail("expected a sequence");
  }

  /// Fails on any key not in `allowed`, and on a key given twice (YAML readers would keep one).
  void allowKeys(std::initializer_list<const char*> allowed) const {
    requireMap();
    std::set<std::string> ok(allowed.begin(), allowed.end()), seen;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!ok.count(key)) child(key).fail("unknown key");
      if (!seen.insert(key).second) child(key).fail("duplicate key");
    }
  }

  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }

  Reader child(const std::string& key) const {
    return Reader(node_[key], path_.empty() ? printable(key) : path_ + "." + printable(key));
  }
  Reader required(const std::string& key) const {
    requireMap();
    if (!has(key)) child(key).fail("missing required key");
    return child(key);
  }
  std::size_t size() const { return node_.size(); }
  Reader at(std::size_t i) const { return Reader(node_[i], path_ + "[" + std::to_string(i) + "]"); }

  double number() const {
    if (!node_.IsScalar()) fail("expected a number");
    double v = 0.0;
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number, got '" + printable(node_.Scalar()) + "'");
    }
    if (!std::isfinite(v)) fail("must be a finite number, got '" + printable(node_.Scalar()) + "'");
    return v;
  }
  std::string string() const {
    if (!node_.IsScalar()) fail("expected a string");
    if (!validUtf8(node_.Scalar())) fail("not valid UTF-8 text");
    return node_.Scalar();
  }
  std::vector<double> numbers() const {
    requireSeq();
    std::vector<double> v;
    for (std::size_t i = 0; i < size(); ++i) v.push_back(at(i).number());
    return v;
  }
  std::vector<std::string> strings() const {
    requireSeq();
    std::vector<std::string> v;
    for (std::size_t i = 0; i < size(); ++i) v.push_back(at(i).string());
    return v;
  }
  Eigen::Vector3d vec3() const {
    const std::vector<double> v = numbers();
    if (v.size() != 3) fail("expected 3 numbers, got " + std::to_string(v.size()));
    return {v[0], v[1], v[2]};
  }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string path_;
};

Pose readPose(const Reader& r) {
  r.allowKeys({"xyz", "rpy", "quat"});
  const Eigen::Vector3d xyz = r.required("xyz").vec3();
  if (r.has("rpy") && r.has("quat")) r.fail("give rpy or quat, not both");
  if (r.has("quat")) {
    const Reader qr = r.child("quat");
    const std::vector<double> q = qr.numbers();
    if (q.size() != 4)
      qr.fail("expected 4 numbers [qx, qy, qz, qw], got " + std::to_string(q.size()));
    const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
    const std::string error = quaternionError(quat);
    if (!error.empty()) qr.fail(error);
    return poseFromXyzQuat(xyz, quat);
  }
  if (r.has("rpy")) {
    const Reader rr = r.child("rpy");
    const Eigen::Vector3d rpy = rr.vec3();
    if (!(rpy.cwiseAbs().maxCoeff() <= limits::kMaxAngle))
      rr.fail("angles must lie within [" + formatNumber(-limits::kMaxAngle) + ", " +
              formatNumber(limits::kMaxAngle) + "] rad");
    return poseFromXyzRpy(xyz, rpy);
  }
  return poseFromXyzRpy(xyz, Eigen::Vector3d::Zero());
}

/// Reads the shape keys of an obstacle or object entry.
Shape readShape(const Reader& r) {
  const Reader t = r.required("shape");
  const std::string type = t.string();
  const auto forbid = [&](const char* key) {
    if (r.has(key)) r.child(key).fail(std::string("not a key of a ") + type);
  };
  if (type == "box") {
    forbid("radius");
    forbid("length");
    return Shape::box(r.required("size").vec3());
  }
  if (type == "sphere") {
    forbid("size");
    forbid("length");
    return Shape::sphere(r.required("radius").number());
  }
  if (type == "cylinder") {
    forbid("size");
    return Shape::cylinder(r.required("radius").number(), r.required("length").number());
  }
  t.fail("unknown shape '" + printable(type) + "' (expected box, sphere or cylinder)");
}

RobotSpec readRobot(const Reader& r, const fs::path& base_dir) {
  r.allowKeys({"model", "urdf", "arm_joints", "tcp_link", "tcp_offset", "gripper", "fingers",
               "srdf", "packages", "base", "start"});
  RobotSpec spec;
  if (r.has("model") == r.has("urdf")) r.fail("give exactly one of model or urdf");
  if (r.has("model")) {
    spec.model = r.child("model").string();
    if (spec.model != "panda")
      r.child("model").fail("unknown built-in model '" + printable(spec.model) +
                            "' (known: panda)");
    for (const char* key :
         {"arm_joints", "tcp_link", "tcp_offset", "gripper", "fingers", "srdf", "packages"})
      if (r.has(key)) r.child(key).fail("only for urdf robots");
  } else {
    const std::string urdf = r.child("urdf").string();
    if (urdf.empty()) r.child("urdf").fail("must not be empty");
    const auto absolute = [&](const std::string& path) {
      return fs::path(path).is_absolute() ? path : (base_dir / path).lexically_normal().string();
    };
    spec.urdf = absolute(urdf);
    spec.problem_dir = base_dir.empty() ? fs::current_path().string() : base_dir.string();
    // A directory, FIFO or device would block or never end in the URDF parser (issue 15).
    std::error_code ec;
    if (fs::exists(spec.urdf, ec) && !fs::is_regular_file(spec.urdf, ec))
      r.child("urdf").fail("'" + printable(spec.urdf) + "' is not a regular file");
    spec.arm_joints = r.required("arm_joints").strings();
    if (spec.arm_joints.empty()) r.child("arm_joints").fail("must not be empty");
    spec.tcp_link = r.required("tcp_link").string();
    if (r.has("tcp_offset")) spec.tcp_offset = readPose(r.child("tcp_offset"));
    if (r.has("gripper")) {
      const Reader g = r.child("gripper");
      g.allowKeys({"max_opening", "finger_depth"});
      GripperSpec gs;
      gs.max_opening = 0;  // unset: from the finger joints' limits
      if (g.has("max_opening")) {
        gs.max_opening = g.child("max_opening").number();
        if (!(gs.max_opening > 0)) g.child("max_opening").fail("must be positive");
      }
      if (g.has("finger_depth")) gs.finger_depth = g.child("finger_depth").number();
      spec.gripper = gs;
    }
    if (r.has("fingers")) spec.fingers = r.child("fingers").strings();
    if (r.has("srdf")) {
      const std::string srdf = r.child("srdf").string();
      if (srdf.empty()) r.child("srdf").fail("must not be empty");
      spec.srdf = absolute(srdf);
    }
    if (r.has("packages")) {
      const Reader packages = r.child("packages");
      packages.requireMap();
      for (const auto& kv : packages.node()) {
        const std::string name = kv.first.as<std::string>();
        if (spec.packages.count(name)) packages.child(name).fail("duplicate key");
        const std::string dir = packages.child(name).string();
        if (dir.empty()) packages.child(name).fail("must not be empty");
        spec.packages[name] = absolute(dir);
      }
    }
  }
  if (r.has("base")) spec.base = readPose(r.child("base"));
  spec.start = r.required("start").numbers();
  const std::size_t dof = spec.model == "panda" ? 7 : spec.arm_joints.size();
  if (spec.start.size() != dof)
    r.child("start").fail("expected " + std::to_string(dof) + " joint values, got " +
                          std::to_string(spec.start.size()));
  return spec;
}

PhysicsParams readPhysics(const Reader& r) {
  r.allowKeys({"time_step", "settle_time", "displacement_tolerance", "friction"});
  PhysicsParams p;
  const auto opt = [&](const char* key, double& v) {
    if (r.has(key)) v = r.child(key).number();
  };
  opt("time_step", p.time_step);
  opt("settle_time", p.settle_time);
  opt("displacement_tolerance", p.displacement_tolerance);
  opt("friction", p.friction);
  return p;
}

Arrangement readArrangement(const Reader& r, const std::vector<Object>& objects) {
  r.requireMap();
  Arrangement a(objects.size(), Pose::Identity());
  std::vector<bool> seen(objects.size(), false);
  for (const auto& kv : r.node()) {
    const std::string name = kv.first.as<std::string>();
    std::size_t i = 0;
    while (i < objects.size() && objects[i].name != name) ++i;
    if (i == objects.size()) r.child(name).fail("no object of that name");
    if (seen[i]) r.child(name).fail("duplicate key");
    a[i] = readPose(r.child(name));
    seen[i] = true;
  }
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (!seen[i]) r.child(objects[i].name).fail("object has no pose");
  return a;
}

Problem parseDocument(const YAML::Node& root, const fs::path& base_dir) {
  const Reader r(root, "");
  r.allowKeys({"name", "robot", "physics", "workspace", "obstacles", "objects", "start", "goal"});
  Problem::Data d;
  d.name = r.required("name").string();
  d.robot = readRobot(r.required("robot"), base_dir);
  if (r.has("physics")) d.physics = readPhysics(r.child("physics"));
  if (r.has("workspace")) {
    const Reader w = r.child("workspace");
    w.allowKeys({"min", "max"});
    d.workspace.min = w.required("min").vec3();
    d.workspace.max = w.required("max").vec3();
  }
  if (r.has("obstacles")) {
    const Reader obs = r.child("obstacles");
    if (!obs.node().IsNull()) {
      obs.requireSeq();
      for (std::size_t i = 0; i < obs.size(); ++i) {
        const Reader e = obs.at(i);
        e.allowKeys({"name", "shape", "size", "radius", "length", "pose"});
        d.obstacles.push_back(
            {e.required("name").string(), readShape(e), readPose(e.required("pose"))});
      }
    }
  }
  const Reader objs = r.required("objects");
  objs.requireSeq();
  if (objs.size() == 0) objs.fail("needs at least one object");
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const Reader e = objs.at(i);
    e.allowKeys({"name", "shape", "size", "radius", "length", "mass", "symmetry"});
    Object o{e.required("name").string(), readShape(e), 0.1};
    if (e.has("mass")) o.mass = e.child("mass").number();
    if (e.has("symmetry")) {
      const Reader sym = e.child("symmetry");
      const std::optional<Symmetry> s = symmetryFromName(sym.string());
      if (!s) sym.fail("must be one of none, box, cube");
      o.symmetry = *s;
    }
    d.objects.push_back(o);
  }
  // Duplicate names are checked by Problem; check them first here so that the arrangement
  // reader's name lookup is unambiguous.
  Problem::Data names_only;
  names_only.objects = d.objects;
  names_only.obstacles = d.obstacles;
  names_only.start = names_only.goal = Arrangement(d.objects.size(), Pose::Identity());
  Problem{names_only};
  d.start = readArrangement(r.required("start"), d.objects);
  d.goal = readArrangement(r.required("goal"), d.objects);
  return Problem(std::move(d));
}

// ---- writing ----

/// `v` as the fewest digits that read back as the same double (0.05, not 0.050000000000000003):
/// std::to_chars' shortest round-trip form, emitted as a plain YAML scalar.
std::string num(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

/// A flow sequence of numbers.
template <class Values>
void emitNumbers(YAML::Emitter& e, const Values& values) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) e << num(v);
  e << YAML::EndSeq;
}

void emitVec(YAML::Emitter& e, const Eigen::Vector3d& v) {
  emitNumbers(e, std::initializer_list<double>{v.x(), v.y(), v.z()});
}

void emitPose(YAML::Emitter& e, const Pose& p) {
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "xyz" << YAML::Value;
  emitVec(e, p.translation());
  if (!p.linear().isIdentity(0.0)) {
    const Eigen::Quaterniond q(p.linear());
    e << YAML::Key << "quat" << YAML::Value;
    emitNumbers(e, std::initializer_list<double>{q.x(), q.y(), q.z(), q.w()});
  }
  e << YAML::EndMap;
}

void emitShape(YAML::Emitter& e, const Shape& s) {
  e << YAML::Key << "shape" << YAML::Value << shapeTypeName(s.type);
  switch (s.type) {
    case Shape::Type::Box:
      e << YAML::Key << "size" << YAML::Value;
      emitVec(e, s.size);
      break;
    case Shape::Type::Sphere:
      e << YAML::Key << "radius" << YAML::Value << num(s.radius);
      break;
    case Shape::Type::Cylinder:
      e << YAML::Key << "radius" << YAML::Value << num(s.radius) << YAML::Key << "length"
        << YAML::Value << num(s.length);
      break;
  }
}

void emitArrangement(YAML::Emitter& e, const Problem& p, const Arrangement& a) {
  e << YAML::BeginMap;
  for (std::size_t i = 0; i < a.size(); ++i) {
    e << YAML::Key << p.objects()[i].name << YAML::Value;
    emitPose(e, a[i]);
  }
  e << YAML::EndMap;
}

/// The line (from 1) where a second YAML document starts in `yaml`: a document marker, `---` at
/// the start of a line (alone or before a space), after the first document's content, or
/// content after a document end (`...`); 0 when there is none. Comments, blank lines and
/// directives are not content.
std::size_t secondDocumentLine(const std::string& yaml) {
  bool content = false, ended = false;
  std::size_t line = 1;
  for (std::size_t at = 0; at < yaml.size(); ++line) {
    const std::size_t end = std::min(yaml.find('\n', at), yaml.size());
    const std::string l = yaml.substr(at, end - at);
    at = end + 1;
    const auto marker = [&l](const char* m) {
      return l.compare(0, 3, m) == 0 &&
             (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    };
    if (marker("---")) {
      if (content) return line;
      continue;
    }
    if (marker("...")) {
      ended = true;
      continue;
    }
    const std::size_t first = l.find_first_not_of(" \t\r");
    if (first == std::string::npos || l[first] == '#' || (first == 0 && l[0] == '%')) continue;
    if (ended) return line;
    content = true;
  }
  return 0;
}

}  // namespace

Problem parseProblem(const std::string& yaml, const std::string& file) {
  try {
    YAML::Node root;
    try {
      // A document after the problem would be silently ignored. Found by its marker, not by
      // yaml-cpp's LoadAll, which the fuzzer drove into a timeout on 413 bytes with NULs.
      if (const std::size_t line = secondDocumentLine(yaml))
        throw InputError("line " + std::to_string(line) +
                         ": a second YAML document (---): a problem file holds one");
      root = YAML::Load(yaml);
    } catch (const YAML::Exception& ex) {
      throw InputError("line " + std::to_string(ex.mark.line + 1) +
                       ": YAML syntax error: " + printable(ex.msg, 200));
    }
    if (!root.IsMap()) throw InputError("(top level): expected a mapping of problem keys");
    return parseDocument(root, fs::absolute(fs::path(file)).parent_path());
  } catch (const InputError& ex) {
    throw InputError(printable(file) + ": " + ex.what());
  } catch (const YAML::Exception& ex) {
    throw InputError(printable(file) + ": " + printable(ex.msg, 200));
  }
}

Problem loadProblem(const std::string& path) {
  const std::string text = readInputFile(path);
  try {
    return parseProblem(text, path);
  } catch (const std::bad_alloc&) {
    throw InputError(printable(path) + ": out of memory loading the problem (" +
                     std::to_string(text.size()) + " bytes)");
  }
}

std::string problemToYaml(const Problem& p) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << p.name();
  const RobotSpec& r = p.robot();
  e << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  if (!r.model.empty()) {
    e << YAML::Key << "model" << YAML::Value << r.model;
  } else {
    e << YAML::Key << "urdf" << YAML::Value << r.urdf;
    e << YAML::Key << "arm_joints" << YAML::Value << YAML::Flow << r.arm_joints;
    e << YAML::Key << "tcp_link" << YAML::Value << r.tcp_link;
    e << YAML::Key << "tcp_offset" << YAML::Value;
    emitPose(e, r.tcp_offset);
    if (r.gripper) {
      e << YAML::Key << "gripper" << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (r.gripper->max_opening > 0)
        e << YAML::Key << "max_opening" << YAML::Value << num(r.gripper->max_opening);
      e << YAML::Key << "finger_depth" << YAML::Value << num(r.gripper->finger_depth)
        << YAML::EndMap;
    }
    if (!r.fingers.empty()) e << YAML::Key << "fingers" << YAML::Value << YAML::Flow << r.fingers;
    if (!r.srdf.empty()) e << YAML::Key << "srdf" << YAML::Value << r.srdf;
    if (!r.packages.empty()) {
      e << YAML::Key << "packages" << YAML::Value << YAML::BeginMap;
      for (const auto& [name, dir] : r.packages) e << YAML::Key << name << YAML::Value << dir;
      e << YAML::EndMap;
    }
  }
  e << YAML::Key << "base" << YAML::Value;
  emitPose(e, r.base);
  e << YAML::Key << "start" << YAML::Value;
  emitNumbers(e, r.start);
  e << YAML::EndMap;
  const PhysicsParams& ph = p.physics();
  e << YAML::Key << "physics" << YAML::Value << YAML::BeginMap << YAML::Key << "time_step"
    << YAML::Value << num(ph.time_step) << YAML::Key << "settle_time" << YAML::Value
    << num(ph.settle_time) << YAML::Key << "displacement_tolerance" << YAML::Value
    << num(ph.displacement_tolerance) << YAML::Key << "friction" << YAML::Value << num(ph.friction)
    << YAML::EndMap;
  e << YAML::Key << "workspace" << YAML::Value << YAML::BeginMap << YAML::Key << "min"
    << YAML::Value;
  emitVec(e, p.workspace().min);
  e << YAML::Key << "max" << YAML::Value;
  emitVec(e, p.workspace().max);
  e << YAML::EndMap;
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& o : p.obstacles()) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << o.name;
    emitShape(e, o.shape);
    e << YAML::Key << "pose" << YAML::Value;
    emitPose(e, o.pose);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const Object& o : p.objects()) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << o.name;
    emitShape(e, o.shape);
    e << YAML::Key << "mass" << YAML::Value << num(o.mass);
    if (o.symmetry != Symmetry::None)
      e << YAML::Key << "symmetry" << YAML::Value << symmetryName(o.symmetry);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "start" << YAML::Value;
  emitArrangement(e, p, p.start());
  e << YAML::Key << "goal" << YAML::Value;
  emitArrangement(e, p, p.goal());
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void saveProblem(const Problem& problem, const std::string& path) {
  writeFileAtomically(path, problemToYaml(problem));
}

}  // namespace sast
