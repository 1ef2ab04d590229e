// SPDX-License-Identifier: BSD-3-Clause
// The generic IK of URDF arms (chain.h).
#include "sast/robot/chain.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sast::chain {

namespace {

Eigen::Matrix3d cross(const Eigen::Vector3d& a) {
  Eigen::Matrix3d k;
  k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return k;
}

// The seeds given per pass over the seed table.
constexpr std::size_t kBatch = 8;
// The seed distance: squared position distance (m^2) plus 0.05 m^2 times the squared Frobenius
// norm of the rotation difference (for small angles 2 angle^2: 0.1 m^2 per rad^2, a radian
// weighing as 0.32 m); the keys hold the rotation entries scaled by its square root.
const float kRotationScale = std::sqrt(0.05f);
// m: the edge of the seed table's grid cells.
constexpr float kCell = 0.1f;
// The rings of cells around the target's that a seed search covers (more while too few).
constexpr int kRings = 1;

}  // namespace

Joint::Joint(const Pose& before_, const Eigen::Vector3d& axis_, bool prismatic_, std::size_t index_)
    : before(before_), axis(axis_.normalized()), prismatic(prismatic_), index(index_) {
  b = before.linear();
  bk = b * cross(axis);
  bk2 = bk * cross(axis);
}

Pose Chain::forward(const double* q, Eigen::Vector3d* axes, Eigen::Vector3d* origins) const {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const Joint& c = joints[k];
    p += r * c.before.translation();
    const double v = q[c.index];
    if (c.prismatic) {
      r = r * c.b;
      const Eigen::Vector3d axis = r * c.axis;
      if (axes) axes[k] = axis, origins[k] = p;
      p += v * axis;
    } else {
      if (axes) axes[k] = r * (c.b * c.axis), origins[k] = p;
      const Eigen::Matrix3d turn = c.b + std::sin(v) * c.bk + (1 - std::cos(v)) * c.bk2;
      r = r * turn;
    }
  }
  Pose t = Pose::Identity();
  t.linear() = r * tcp.linear();
  t.translation() = p + r * tcp.translation();
  return t;
}

Eigen::Matrix<float, 12, 1> SeedTable::key(const Pose& p) const {
  Eigen::Matrix<float, 12, 1> k;
  k.head<3>() = p.translation().cast<float>();
  const Eigen::Matrix3d r = p.linear();
  k.tail<9>() =
      kRotationScale * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(r.data()).cast<float>();
  return k;
}

Eigen::Vector3i SeedTable::cellOf(const Eigen::Vector3f& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) {
    const float f = std::floor((p[a] - origin_[a]) / kCell);
    c[a] = f < 0 ? 0 : f >= cells_[a] ? cells_[a] - 1 : static_cast<int>(f);
  }
  return c;
}

SeedTable::SeedTable(const Chain& chain, const JointVector& lower, const JointVector& upper,
                     int size) {
  std::mt19937_64 rng(1);
  const auto n = static_cast<Eigen::Index>(std::max(0, size));
  Eigen::MatrixXd confs(chain.dof, n);
  Eigen::Matrix<float, 12, Eigen::Dynamic> keys(12, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < chain.dof; ++i)
      confs(i, k) = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
    keys.col(k) = key(chain.forward(confs.col(k).data()));
  }
  // The grid over the TCP positions; the seeds sorted by cell (counting sort).
  if (n > 0) {
    origin_ = keys.topRows<3>().rowwise().minCoeff();
    const Eigen::Vector3f extent = keys.topRows<3>().rowwise().maxCoeff() - origin_;
    for (int a = 0; a < 3; ++a) cells_[a] = static_cast<int>(extent[a] / kCell) + 1;
  }
  const auto index = [&](const Eigen::Vector3i& c) {
    return static_cast<std::size_t>(c.x() + cells_.x() * (c.y() + cells_.y() * c.z()));
  };
  start_.assign(static_cast<std::size_t>(cells_.prod()) + 1, 0);
  std::vector<std::size_t> cell(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) ++start_[cell[k] = index(cellOf(keys.col(k).head<3>()))];
  std::size_t sum = 0;
  for (auto& s : start_) sum += std::exchange(s, sum);
  confs_.resize(confs.rows(), n);
  keys_.resize(12, n);
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto to = static_cast<Eigen::Index>(fill[cell[k]]++);
    confs_.col(to) = confs.col(k);
    keys_.col(to) = keys.col(k);
  }
}

SeedTable::Nearest::Nearest(const SeedTable& table, const Pose& target)
    : table_(table), key_(table.key(target)), cell_(table.cellOf(key_.head<3>())) {
  batch_.reserve(kBatch);
}

std::size_t SeedTable::Nearest::next() {
  if (batch_.empty() && given_ < table_.size()) refill();
  if (batch_.empty()) return table_.size();
  last_ = batch_.back();
  batch_.pop_back();
  ++given_;
  return last_.second;
}

void SeedTable::Nearest::refill() {
  // The kBatch nearest after the last given (in (distance, index) order), farthest first, among
  // the seeds in the cells within Chebyshev distance kRings of the target's (further rings while
  // that gives fewer than kBatch).
  const SeedTable& t = table_;
  const auto consider = [&](int x, int y, int z) {
    const std::size_t i = static_cast<std::size_t>(x + t.cells_.x() * (y + t.cells_.y() * z));
    for (std::size_t k = t.start_[i]; k < t.start_[i + 1]; ++k) {
      const std::pair<float, std::size_t> d{
          (t.keys_.col(static_cast<Eigen::Index>(k)) - key_).squaredNorm(), k};
      if (!(last_ < d)) continue;
      if (batch_.size() == kBatch) {
        if (!(d < batch_.front())) continue;
        batch_.erase(batch_.begin());
      }
      batch_.insert(
          std::find_if(batch_.begin(), batch_.end(), [&](const auto& b) { return b < d; }), d);
    }
  };
  const Eigen::Vector3i top = t.cells_ - Eigen::Vector3i::Ones();
  for (int r = 0; r < t.cells_.maxCoeff(); ++r) {
    if (r > kRings && batch_.size() == kBatch) break;
    // The shell of cells at Chebyshev distance r: whole rows where z or y is on it, else the
    // two ends of the row.
    const Eigen::Vector3i lo = (cell_.array() - r).max(0);
    const Eigen::Vector3i hi = (cell_.array() + r).min(top.array());
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y) {
        if (std::abs(z - cell_.z()) == r || std::abs(y - cell_.y()) == r) {
          for (int x = lo.x(); x <= hi.x(); ++x) consider(x, y, z);
        } else {
          if (cell_.x() - r >= 0) consider(cell_.x() - r, y, z);
          if (r > 0 && cell_.x() + r <= top.x()) consider(cell_.x() + r, y, z);
        }
      }
  }
}

namespace {

constexpr double kDamping = 1e-2;  // lambda of (J J^T + lambda^2 I)
constexpr double kMaxStep = 0.3;   // rad (or m) per iteration, largest joint change
// lambda^2 of the self-motion's projection: the null space of J (nearly) exactly.
constexpr double kNullDamping = 1e-10;

// The rotation vector (axis times angle) of rotation matrix r; near the identity, where the
// descent spends most iterations, from its skew part without trigonometry.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));  // 2 sin(a) u
  const double c = 0.5 * (r.trace() - 1);                                            // cos(a)
  if (c > 0.999) return (0.5 + v.squaredNorm() / 48) * v;  // a / sin(a) ~ 1 + sin(a)^2 / 6
  const Eigen::AngleAxisd a(r);
  return a.angle() * a.axis();
}

// The damped-least-squares descent, in fixed-size types for N joints (or Eigen::Dynamic).
template <int N>
class Descent {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Jac = Eigen::Matrix<double, 6, N>;

  Descent(const Chain& chain, const JointVector& lower, const JointVector& upper, const Settings& s,
          const Pose& target)
      : chain_(chain),
        lower_(lower),
        upper_(upper),
        s_(s),
        target_(target),
        j_(Jac::Zero(6, chain.dof)),
        axes_(chain.joints.size()),
        origins_(chain.joints.size()) {}

  // Descends from q (in place) until the pose error is below s_.converged: true when it got
  // there (the Jacobian then is that of q), false after s_.iterations or when stalled.
  bool descend(Vec& q) {
    double checkpoint = std::numeric_limits<double>::infinity();  // error at the last window
    for (int it = 0; it < s_.iterations; ++it) {
      const Eigen::Matrix<double, 6, 1> e = error(q);
      if (e.template head<3>().norm() < s_.converged && e.template tail<3>().norm() < s_.converged)
        return true;
      if (s_.stall_window > 0 && it % s_.stall_window == 0) {
        if (e.norm() > 0.5 * checkpoint) return false;  // stalled (a limit, a local minimum)
        checkpoint = e.norm();
      }
      // Levenberg-Marquardt style: the damping falls with the error (quadratic convergence at
      // the end) but never exceeds kDamping (far from the target, near singularities).
      const double damping2 = std::min(kDamping * kDamping, e.squaredNorm());
      Vec dq = j_.transpose() * normal(damping2).llt().solve(e);
      const double biggest = dq.cwiseAbs().maxCoeff();
      if (biggest > kMaxStep) dq *= kMaxStep / biggest;
      q = (q + dq).cwiseMax(lower_).cwiseMin(upper_);
    }
    return false;
  }

  // `hint` projected on the null space of the last Jacobian (the self-motion), scaled to a
  // largest joint change of s_.self_motion_step; zero when the projection vanishes.
  Vec selfMotion(const Vec& hint) const {
    const Vec v = hint - j_.transpose() * normal(kNullDamping).llt().solve(j_ * hint);
    const double biggest = v.cwiseAbs().maxCoeff();
    if (!(biggest > 1e-9)) return Vec::Zero(hint.size());
    return v * (s_.self_motion_step / biggest);
  }

  Vec clamp(const Vec& q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }
  const Vec& lower() const { return lower_; }
  const Vec& upper() const { return upper_; }

 private:
  Eigen::Matrix<double, 6, 6> normal(double damping2) const {
    Eigen::Matrix<double, 6, 6> a = j_ * j_.transpose();
    a.diagonal().array() += damping2;
    return a;
  }

  // The pose error at q (world frame: angular, then linear), the Jacobian into j_.
  Eigen::Matrix<double, 6, 1> error(const Vec& q) {
    const Pose t = chain_.forward(q.data(), axes_.data(), origins_.data());
    for (std::size_t k = 0; k < chain_.joints.size(); ++k) {
      auto col = j_.col(chain_.joints[k].index);
      if (chain_.joints[k].prismatic) {
        col.template head<3>().setZero();
        col.template tail<3>() = axes_[k];
      } else {
        col.template head<3>() = axes_[k];
        col.template tail<3>() = axes_[k].cross(t.translation() - origins_[k]);
      }
    }
    Eigen::Matrix<double, 6, 1> e;
    e.template head<3>() = rotationVector(target_.linear() * t.linear().transpose());
    e.template tail<3>() = target_.translation() - t.translation();
    return e;
  }

  const Chain& chain_;
  const Vec lower_, upper_;
  const Settings& s_;
  const Pose target_;
  Jac j_;
  std::vector<Eigen::Vector3d> axes_, origins_;
};

template <int N>
void solveWith(const Chain& chain, const SeedTable& seeds, const JointVector& lower,
               const JointVector& upper, const Settings& s, const Pose& target,
               std::mt19937_64& rng, int max_solutions,
               const std::function<bool(const JointVector&)>& accept) {
  using Vec = typename Descent<N>::Vec;
  Descent<N> descent(chain, lower, upper, s, target);
  const std::size_t n = chain.dof;
  int taken = 0;
  // Offers q; true when the solver is done.
  const auto offer = [&](const Vec& q, bool* accepted) {
    *accepted = accept(JointVector(q));
    if (*accepted) ++taken;
    return taken >= max_solutions;
  };
  const bool redundant = chain.joints.size() > 6 && s.self_motion_steps > 0;
  SeedTable::Nearest nearest(seeds, target);
  const int seeded = std::min<int>(static_cast<int>(seeds.size()), s.restarts / 2);
  for (int restart = 0; restart < s.restarts; ++restart) {
    Vec q(n);
    if (restart < seeded) {
      q = seeds.conf(nearest.next());
    } else {
      for (std::size_t i = 0; i < n; ++i)
        q[i] = std::uniform_real_distribution<double>(descent.lower()[i], descent.upper()[i])(rng);
    }
    if (!descent.descend(q)) continue;
    bool accepted = false;
    if (offer(q, &accepted)) return;
    if (!accepted || !redundant) continue;
    // The self-motion through q: a random direction projected on the null space, walked both
    // ways in turn, each step re-converged; a side ends at a step that fails.
    Vec hint(n);
    for (std::size_t i = 0; i < n; ++i) hint[i] = std::normal_distribution<double>()(rng);
    const Vec first = descent.selfMotion(hint);
    if (!(first.cwiseAbs().maxCoeff() > 0)) continue;
    struct Side {
      Vec q, step;
      bool alive;
    };
    Side sides[2] = {{q, first, true}, {q, -first, true}};
    for (int steps = 0; steps < s.self_motion_steps && (sides[0].alive || sides[1].alive);) {
      for (Side& side : sides) {
        if (!side.alive || steps >= s.self_motion_steps) continue;
        Vec next = descent.clamp(side.q + side.step);
        side.alive = descent.descend(next);
        if (!side.alive) continue;
        if (offer(next, &side.alive)) return;
        if (!side.alive) continue;
        ++steps;
        side.step = descent.selfMotion(side.step);
        side.q = next;
      }
    }
  }
}

}  // namespace

void solve(const Chain& chain, const SeedTable& seeds, const JointVector& lower,
           const JointVector& upper, const Settings& settings, const Pose& target,
           std::mt19937_64& rng, int max_solutions,
           const std::function<bool(const JointVector&)>& accept) {
  switch (chain.dof) {
    case 6:
      return solveWith<6>(chain, seeds, lower, upper, settings, target, rng, max_solutions, accept);
    case 7:
      return solveWith<7>(chain, seeds, lower, upper, settings, target, rng, max_solutions, accept);
    default:
      return solveWith<Eigen::Dynamic>(chain, seeds, lower, upper, settings, target, rng,
                                       max_solutions, accept);
  }
}

}  // namespace sast::chain
