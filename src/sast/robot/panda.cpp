// SPDX-License-Identifier: BSD-3-Clause
#include "sast/robot/panda.h"

#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>

namespace sast::panda {

namespace {

using dart::dynamics::BodyNode;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kPi = 3.14159265358979323846;

// Modified (Craig) DH lengths of the Panda, metres: link offsets d_i and lengths a_i.
constexpr double kD1 = 0.333;       // base to shoulder (joint 2)
constexpr double kD3 = 0.316;       // shoulder to elbow, along z3
constexpr double kD5 = 0.384;       // elbow to wrist, along z5
constexpr double kA4 = 0.0825;      // elbow offsets (a_4 = +0.0825, a_5 = -0.0825)
constexpr double kA7 = 0.088;       // wrist offset (a_7)
constexpr double kDFlange = 0.107;  // joint 7 to flange

// Joint origins of franka_description (xyz, rpy of joint i in link i-1); axes are all +z.
struct JointOrigin {
  Vec3 xyz, rpy;
};
const std::array<JointOrigin, kDof> kJointOrigins{{
    {{0, 0, kD1}, {0, 0, 0}},
    {{0, 0, 0}, {-kPi / 2, 0, 0}},
    {{0, -kD3, 0}, {kPi / 2, 0, 0}},
    {{kA4, 0, 0}, {kPi / 2, 0, 0}},
    {{-kA4, kD5, 0}, {-kPi / 2, 0, 0}},
    {{0, 0, 0}, {kPi / 2, 0, 0}},
    {{kA7, 0, 0}, {kPi / 2, 0, 0}},
}};

Mat3 rotX(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 rotZ(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// A capsule of franka_description's collision model: centre, axis ('x', 'y' or 'z'), radius and
// length of its cylindrical part, in `frame` (relative to the body).
void addCapsule(BodyNode* body, const Vec3& xyz, char axis, double radius, double length,
                const Pose& frame = Pose::Identity()) {
  Pose t = Pose::Identity();
  t.translation() = xyz;
  if (axis == 'x') t.linear() = Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix();
  if (axis == 'y') t.linear() = rotX(kPi / 2);
  auto* node = body->createShapeNodeWith<dart::dynamics::CollisionAspect>(
      std::make_shared<dart::dynamics::CapsuleShape>(radius, length));
  node->setRelativeTransform(frame * t);
}

void addBox(BodyNode* body, const Vec3& xyz, const Vec3& size, double roll = 0.0) {
  auto* node = body->createShapeNodeWith<dart::dynamics::CollisionAspect>(
      std::make_shared<dart::dynamics::BoxShape>(size));
  Pose t = Pose::Identity();
  t.translation() = xyz;
  t.linear() = rotX(roll);
  node->setRelativeTransform(t);
}

// One finger, in its own frame (the left finger's; the right one is turned pi about z): the
// boxes of franka_description's finger collision model (pad, tip plate, diagonal, screw mount).
void addFingerBoxes(BodyNode* finger) {
  addBox(finger, {0, 0.00758, 0.04525}, {0.0175, 0.0152, 0.0185});
  addBox(finger, {0, 0.0015, 0.06}, {0.018, 0.003, 0.015});
  addBox(finger, {0, 0.0159, 0.02835}, {0.0175, 0.007, 0.0235}, kPi / 6);
  addBox(finger, {0, 0.0185, 0.011}, {0.022, 0.015, 0.02});
}

BodyNode* addWeld(const dart::dynamics::SkeletonPtr& skel, BodyNode* parent,
                  const std::string& joint, const std::string& body, const Pose& transform) {
  dart::dynamics::WeldJoint::Properties props;
  props.mName = joint;
  props.mT_ParentBodyToJoint = transform;
  BodyNode::Properties body_props;
  body_props.mName = body;
  return skel->createJointAndBodyNodePair<dart::dynamics::WeldJoint>(parent, props, body_props)
      .second;
}

// Every equivalent of `q` (q + 2*pi*k) that lies within [lo, hi]; q itself if none does (the
// caller's limit check then rejects it).
double wrapInto(double q, double lo, double hi) {
  for (double shift : {0.0, 2 * kPi, -2 * kPi})
    if (q + shift >= lo && q + shift <= hi) return q + shift;
  return q;
}

}  // namespace

GripperSpec gripper() {
  GripperSpec g;
  g.max_opening = 2 * kFingerTravel;
  g.finger_depth = kTcpDistance - 0.08;
  return g;
}

Pose tcpInHand() {
  Pose t = Pose::Identity();
  t.translation() = Vec3(0, 0, kTcpDistance);
  return t;
}

Pose flangeInTcp() {
  Pose hand = Pose::Identity();
  hand.linear() = rotZ(kHandYaw);
  return (hand * tcpInHand()).inverse();
}

Pose jointOrigin(int i) { return poseFromXyzRpy(kJointOrigins[i].xyz, kJointOrigins[i].rpy); }

Pose flangeInLink7() {
  Pose t = Pose::Identity();
  t.translation() = Vec3(0, 0, kDFlange);
  return t;
}

dart::dynamics::SkeletonPtr makeSkeleton(const Pose& base) {
  auto skel = dart::dynamics::Skeleton::create("panda");
  BodyNode* link = addWeld(skel, nullptr, "panda_base_joint", "panda_link0", base);
  addCapsule(link, {-0.075, 0, 0.06}, 'x', 0.06, 0.03);

  for (int i = 0; i < kDof; ++i) {
    dart::dynamics::RevoluteJoint::Properties props;
    props.mName = "panda_joint" + std::to_string(i + 1);
    props.mAxis = Vec3::UnitZ();
    props.mT_ParentBodyToJoint = jointOrigin(i);
    props.mPositionLowerLimits[0] = kLower[i];
    props.mPositionUpperLimits[0] = kUpper[i];
    BodyNode::Properties body_props;
    body_props.mName = "panda_link" + std::to_string(i + 1);
    link = skel->createJointAndBodyNodePair<dart::dynamics::RevoluteJoint>(link, props, body_props)
               .second;
  }
  // The links' capsules (franka_description's collision capsules; link 7's are given in a
  // frame turned pi/4 about z).
  const auto body = [&](int i) { return skel->getBodyNode("panda_link" + std::to_string(i)); };
  addCapsule(body(1), {0, 0, -0.1915}, 'z', 0.06, 0.283);
  addCapsule(body(2), {0, 0, 0}, 'z', 0.06, 0.12);
  addCapsule(body(3), {0, 0, -0.145}, 'z', 0.06, 0.15);
  addCapsule(body(4), {0, 0, 0}, 'z', 0.06, 0.12);
  addCapsule(body(5), {0, 0, -0.26}, 'z', 0.06, 0.10);
  addCapsule(body(5), {0, 0.08, -0.13}, 'z', 0.025, 0.14);
  addCapsule(body(6), {0, 0, -0.03}, 'z', 0.05, 0.08);
  Pose link7_frame = Pose::Identity();
  link7_frame.linear() = rotZ(kPi / 4);
  addCapsule(body(7), {0, 0, 0.01}, 'z', 0.04, 0.14, link7_frame);
  addCapsule(body(7), {0.06, 0, 0.082}, 'x', 0.03, 0.01, link7_frame);

  // The hand sits on the flange (franka_description's panda_link8, 0.107 m along link 7's z),
  // turned by kHandYaw. It is welded straight to link 7, without the shapeless link 8 between, so
  // that hand and link 7 are adjacent bodies (their capsules overlap; self-collision checks
  // that skip adjacent bodies must skip them).
  Pose hand_mount = flangeInLink7();
  hand_mount.linear() = rotZ(kHandYaw);
  BodyNode* hand = addWeld(skel, body(7), "panda_hand_joint", kTcpLink, hand_mount);
  // The palm: franka_description's first hand capsule. Its second one (at z = 0.10) encloses the
  // space between the fingers and would collide with every held object, so it is left out.
  addCapsule(hand, {0, 0, 0.04}, 'y', 0.04, 0.1);
  Pose left = Pose::Identity();
  left.translation() = Vec3(0, kFingerTravel, 0.0584);
  addFingerBoxes(addWeld(skel, hand, "panda_finger_joint1", "panda_leftfinger", left));
  Pose right = Pose::Identity();
  right.translation() = Vec3(0, -kFingerTravel, 0.0584);
  right.linear() = rotZ(kPi);
  addFingerBoxes(addWeld(skel, hand, "panda_finger_joint2", "panda_rightfinger", right));
  return skel;
}

// Geometry used below (frames of the modified DH convention, O_i the origin of frame i):
//  - O2 = (0, 0, d1) is fixed; O3 = O2 + d3 z3; O4 = O3 + a4 x3; O5 = O6 = O4 - a4 x4 + d5 y4.
//  - Given q7 and the flange pose, frame 6 and O6 are known: R7 = R6 Rx(pi/2) Rz(q7) and
//    O7 = O6 + a7 x6.
//  - |O2 O6| fixes q4 (a triangle with two fixed sides, expressed in frame 4).
//  - O2, O3, O4, O6 lie in the plane through O4 normal to z4 ("elbow plane"); z5 = y4 lies in it.
//    The plane may swivel about the line O2-O6 by an angle phi; joint 5 can only reach z6 if
//    z5 is normal to z6, a condition P cos(phi) + Q sin(phi) + S = 0 with up to two roots.
//  - With frame 4 known: R3 = R1 R2 R3 = Rz(q1) Ry(q2) Rz(q3) (a ZYZ decomposition with two
//    branches), and q5, q6 follow from frames 4 and 6.
std::vector<Eigen::Matrix<double, kDof, 1>> flangeIk(const Pose& flange, double q7) {
  std::vector<Eigen::Matrix<double, kDof, 1>> out;
  const Mat3 r7 = flange.linear();
  const Vec3 o7 = flange.translation() - kDFlange * r7.col(2);
  const Mat3 r6 = r7 * rotZ(q7).transpose() * rotX(kPi / 2).transpose();
  const Vec3 o6 = o7 - kA7 * r6.col(0);
  const Vec3 z6 = r6.col(2);
  const Vec3 o2(0, 0, kD1);
  const Vec3 w = o6 - o2;
  const double d = w.norm();
  if (d < 1e-9) return out;
  const Vec3 w_hat = w / d;

  // q4: with u = O2 and v = O6 in frame-4 coordinates, u.v = A cos(q4) + B sin(q4) = K.
  const double a = kA4 * kA4 - kD3 * kD5;
  const double b = kA4 * (kD3 + kD5);
  const double l24_sq = kD3 * kD3 + kA4 * kA4;
  const double l46_sq = kD5 * kD5 + kA4 * kA4;
  const double k = (l24_sq + l46_sq - d * d) / 2;
  const double rho = std::hypot(a, b);
  if (std::abs(k) > rho) return out;
  const double q4_base = std::atan2(b, a);
  const double q4_delta = std::acos(k / rho);
  const Vec3 v(-kA4, kD5, 0);

  for (double q4_raw : {q4_base + q4_delta, q4_base - q4_delta}) {
    const double q4 = wrapInto(std::remainder(q4_raw, 2 * kPi), kLower[3], kUpper[3]);
    const double c4 = std::cos(q4), s4 = std::sin(q4);
    const Vec3 u(-kA4 * c4 - kD3 * s4, kA4 * s4 - kD3 * c4, 0);
    const Vec3 s = (v - u).normalized();
    const Mat3 r0 = Eigen::Quaterniond::FromTwoVectors(s, w_hat).toRotationMatrix();
    const Vec3 y0 = r0.col(1);  // z5 before swivelling
    const double wy = w_hat.dot(y0), wz = w_hat.dot(z6);
    const double p = z6.dot(y0) - wy * wz;
    const double q = z6.dot(w_hat.cross(y0));
    const double sc = wy * wz;
    const double pq = std::hypot(p, q);
    if (pq < 1e-12 || std::abs(sc) > pq) continue;
    const double phi_base = std::atan2(q, p);
    const double phi_delta = std::acos(-sc / pq);
    for (double phi : {phi_base + phi_delta, phi_base - phi_delta}) {
      const Mat3 r4 = Eigen::AngleAxisd(phi, w_hat).toRotationMatrix() * r0;
      // Joints 5 and 6: R5 = R4 Rx(-pi/2) Rz(q5) with -y5 = z6, then R6 = R5 Rx(pi/2) Rz(q6).
      const Vec3 m = r4.transpose() * (-z6);
      const double q5 = std::atan2(-m.x(), -m.z());
      const Mat3 r5 = r4 * rotX(-kPi / 2) * rotZ(q5);
      const Mat3 n = (r5 * rotX(kPi / 2)).transpose() * r6;
      const double q6 = wrapInto(std::atan2(n(1, 0), n(0, 0)), kLower[5], kUpper[5]);
      // Joints 1-3: R3 = R4 (Rx(pi/2) Rz(q4))^T = Rz(q1) Ry(q2) Rz(q3).
      const Mat3 r3 = r4 * (rotX(kPi / 2) * rotZ(q4)).transpose();
      const double c2 = std::clamp(r3(2, 2), -1.0, 1.0);
      const double s2_abs = std::sqrt(1 - c2 * c2);
      for (double sign : {1.0, -1.0}) {
        double q1, q2, q3;
        if (s2_abs < 1e-9) {  // shoulder singularity: only q1 + q3 matters; split it evenly
          q2 = c2 > 0 ? 0.0 : kPi;
          const double sum = std::atan2(r3(1, 0), r3(0, 0));
          q1 = q3 = sum / 2;
          if (sign < 0) continue;
        } else {
          q2 = sign * std::atan2(s2_abs, c2);
          q1 = std::atan2(sign * r3(1, 2), sign * r3(0, 2));
          q3 = std::atan2(sign * r3(2, 1), -sign * r3(2, 0));
        }
        Eigen::Matrix<double, kDof, 1> sol;
        sol << q1, q2, q3, q4, q5, q6, q7;
        out.push_back(sol);
      }
    }
  }
  return out;
}

}  // namespace sast::panda
