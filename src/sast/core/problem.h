// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sast/core/limits.h"
#include "sast/core/pose.h"
#include "sast/core/symmetry.h"

namespace sast {

/// A primitive rigid-body shape, in its own frame (centred at the origin).
struct Shape {
  enum class Type { Box, Sphere, Cylinder };
  Type type = Type::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< Box: full extents along x, y, z.
  double radius = 0.0;                             ///< Sphere and cylinder.
  double length = 0.0;                             ///< Cylinder: extent along local z.

  static Shape box(const Eigen::Vector3d& size);
  static Shape sphere(double radius);
  static Shape cylinder(double radius, double length);

  /// Half extents of the shape's axis-aligned bounding box in its own frame.
  Eigen::Vector3d halfExtents() const;
};

/// The name used for a shape type in problem files ("box", "sphere", "cylinder").
const char* shapeTypeName(Shape::Type type);

/// A static obstacle: never moves.
struct Obstacle {
  std::string name;
  Shape shape;
  Pose pose = Pose::Identity();
};

/// A movable rigid object.
struct Object {
  std::string name;
  Shape shape;
  double mass = 0.1;  ///< kg
  /// Turns of its own frame after which it looks the same: poses that differ by one are the
  /// same pose for the goal test, Connect and the arrangement distance (docs/formats.md).
  Symmetry symmetry = Symmetry::None;
};

/// Parallel-jaw gripper of a URDF robot.
struct GripperSpec {
  /// m, widest graspable object width; 0 (a problem file without gripper.max_opening): the
  /// opening the finger joints' limits give, 0.08 for a robot without finger joints.
  double max_opening = 0.08;
  double finger_depth = 0.04;  ///< m, how far the fingers reach past the TCP towards the palm
};

/// The robot section of a problem file. Either `model` names a built-in robot ("panda"), or
/// `urdf` is set (absolute path) together with arm_joints and tcp_link.
struct RobotSpec {
  std::string model;                    ///< built-in model name, empty for a URDF robot
  std::string urdf;                     ///< absolute path to a URDF file, empty for a model
  std::vector<std::string> arm_joints;  ///< planned joints, in order (URDF robots)
  std::string tcp_link;                 ///< link whose frame is the grasp frame (URDF)
  Pose tcp_offset = Pose::Identity();   ///< TCP relative to tcp_link (URDF)
  std::optional<GripperSpec> gripper;   ///< gripper geometry (URDF); built-ins know theirs
  /// Finger joints (URDF); empty: found below the hand that carries tcp_link. Their mimic joints
  /// follow them.
  std::vector<std::string> fingers;
  std::string srdf;  ///< absolute path to an SRDF file whose disable_collisions apply, or empty
  /// package:// package directories (absolute paths) given in the problem file, by name.
  std::map<std::string, std::string> packages;
  /// Folder of the problem file, searched for package:// packages after the URDF's ancestors
  /// (empty: not searched).
  std::string problem_dir;
  Pose base = Pose::Identity();  ///< robot base pose in the world
  std::vector<double> start;     ///< q_start, one value per arm joint
};

/// Physics parameters of the embedded simulator; the defaults are those of the problem file.
struct PhysicsParams {
  double time_step = 0.001;               ///< s, simulator step
  double settle_time = 1.0;               ///< s, simulated time of one Stable() check
  double displacement_tolerance = 0.005;  ///< m, max object displacement in Stable()
  double friction = 0.8;                  ///< Coulomb friction coefficient of every body
};

/// Axis-aligned sampling bounds for object centres.
struct Workspace {
  Eigen::Vector3d min{0.30, -0.35, 0.00};
  Eigen::Vector3d max{0.75, 0.35, 0.35};
};

/// An object reconfiguration problem (Definition 5 of the paper). Immutable once built; build
/// one with Problem::Builder or loadProblem().
class Problem {
 public:
  /// All the parts of a problem; Problem's constructor validates them.
  struct Data {
    std::string name;
    RobotSpec robot;
    PhysicsParams physics;
    Workspace workspace;
    std::vector<Obstacle> obstacles;
    std::vector<Object> objects;
    Arrangement start;  ///< indexed like objects
    Arrangement goal;   ///< indexed like objects
  };

  /// Validates `data` (unique names, one start and goal pose per object, every number within
  /// its limits::) and throws InputError on the first violation, naming its key path.
  explicit Problem(Data data);

  /// Throws InputError, naming `where` and the object, unless `a` has one pose per object, each
  /// within the limits:: a start or goal pose must keep (for arrangements from other sources
  /// than a problem or plan file, which are checked as they load).
  void requireArrangement(const Arrangement& a, const std::string& where) const;

  const std::string& name() const { return d_.name; }
  const RobotSpec& robot() const { return d_.robot; }
  const PhysicsParams& physics() const { return d_.physics; }
  const Workspace& workspace() const { return d_.workspace; }
  const std::vector<Obstacle>& obstacles() const { return d_.obstacles; }
  const std::vector<Object>& objects() const { return d_.objects; }
  const Arrangement& start() const { return d_.start; }
  const Arrangement& goal() const { return d_.goal; }
  const Data& data() const { return d_; }

  /// Each object's symmetry, indexed like objects().
  std::vector<Symmetry> symmetries() const;

  /// Index of the object called `name`, or -1.
  int objectIndex(const std::string& name) const;

 private:
  Data d_;
};

}  // namespace sast
