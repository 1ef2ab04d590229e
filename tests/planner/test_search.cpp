// SPDX-License-Identifier: BSD-3-Clause
// Search (Algorithms 1-3) on a scripted world, in milliseconds: objects are points on a line
// that collide when they share a slot; the arm is one joint whose value is the x of the pose it
// holds an object at, and TRANSIT / TRANSFER are straight lines. Extend, Connect, the counts of
// each outcome and the path through both trees (continuity of every motion, one object per
// step) are checked directly; the e2e tests run the same search on the real simulator.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "sast/planner/search.h"

namespace sast {
namespace {

Pose at(double x) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, 0, 0);
  return p;
}

Arrangement line(std::initializer_list<double> xs) {
  Arrangement a;
  for (const double x : xs) a.push_back(at(x));
  return a;
}

JointVector conf(double x) { return JointVector::Constant(1, x); }

/// The scripted world: objects collide when closer than 0.5; an object in `unreachable` has no
/// IK; `transit_fails` TRANSIT queries fail before the rest succeed; everything is stable.
class LineWorld : public SearchChecks {
 public:
  std::set<int> unreachable;
  int transit_fails = 0;
  int collision_checks = 0, grasp_queries = 0, transits = 0, transfers = 0;

  bool collisionFree(const Arrangement& a) override {
    ++collision_checks;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = i + 1; j < a.size(); ++j)
        if ((a[i].translation() - a[j].translation()).norm() < 0.5) return false;
    return true;
  }
  bool stableWithout(const Arrangement&, int) override { return true; }
  bool stableWith(const Arrangement&, int) override { return true; }
  std::optional<GraspConfs> sampleGraspConfs(
      const Arrangement& cur, int o, const Pose& target, std::mt19937_64&, MotionFailure* why,
      const ompl::base::PlannerTerminationCondition&) override {
    ++grasp_queries;
    if (unreachable.count(o)) {
      *why = {MotionStatus::Unreachable, "scripted", StraightSegment::None, StraightCause::None};
      return std::nullopt;
    }
    return GraspConfs{Pose::Identity(), conf(cur[static_cast<std::size_t>(o)].translation().x()),
                      conf(target.translation().x())};
  }
  std::optional<JointPath> transit(const Arrangement&, const JointVector& from,
                                   const JointVector& to, MotionFailure*,
                                   const ompl::base::PlannerTerminationCondition&) override {
    ++transits;
    if (transit_fails > 0) {
      --transit_fails;
      return std::nullopt;
    }
    return JointPath{from, to};
  }
  std::optional<JointPath> transfer(const Arrangement&, int, const Pose&, const JointVector& from,
                                    const JointVector& to, MotionFailure*,
                                    const ompl::base::PlannerTerminationCondition&) override {
    ++transfers;
    return JointPath{from, to};
  }
};

const ompl::base::PlannerTerminationCondition& never() {
  static const ompl::base::PlannerTerminationCondition c =
      ompl::base::plannerNonTerminatingCondition();
  return c;
}

/// The samples of `list` in turn, then none.
Search::Sampler fromList(std::vector<Arrangement> list) {
  auto next = std::make_shared<std::size_t>(0);
  return [list = std::move(list),
          next](const ompl::base::PlannerTerminationCondition&) -> std::optional<Arrangement> {
    if (*next >= list.size()) return std::nullopt;
    return list[(*next)++];
  };
}

struct Fixture {
  explicit Fixture(Arrangement start, Arrangement goal, std::uint64_t seed = 1,
                   const ompl::base::PlannerTerminationCondition& stop = never())
      : symmetries(start.size(), Symmetry::None),
        search(start, conf(-1), goal, symmetries, world, SearchSettings{true, 1, seed}, stop),
        start_(std::move(start)),
        goal_(std::move(goal)) {}
  std::vector<Symmetry> symmetries;
  LineWorld world;
  Search search;
  Arrangement start_, goal_;
};

/// Every step moves exactly its object, from its pose before to its pose after, and every motion
/// starts where the arm is: q_start, then the place of the step before.
void expectConnectedPlan(const Plan& plan, const std::vector<Search::StepEnds>& ends,
                         const Arrangement& start, const Arrangement& goal) {
  ASSERT_EQ(plan.arrangements.size(), plan.steps.size() + 1);
  ASSERT_EQ(ends.size(), plan.steps.size());
  EXPECT_TRUE(approxEqual(plan.arrangements.front(), start, 1e-12));
  EXPECT_TRUE(approxEqual(plan.arrangements.back(), goal, 1e-12));
  JointVector q = conf(-1);
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k));
    const PlanStep& s = plan.steps[k];
    const auto o = static_cast<std::size_t>(s.object);
    for (std::size_t i = 0; i < start.size(); ++i) {
      const bool same = approxEqual(plan.arrangements[k][i], plan.arrangements[k + 1][i], 1e-12);
      EXPECT_EQ(same, i != o) << "object " << i;
    }
    ASSERT_EQ(s.transit.size(), 2u);
    ASSERT_EQ(s.transfer.size(), 2u);
    EXPECT_EQ(s.transit.front(), q);
    EXPECT_EQ(s.transit.back(), s.transfer.front());
    EXPECT_EQ(s.transfer.front()[0], plan.arrangements[k][o].translation().x());
    EXPECT_EQ(s.transfer.back()[0], plan.arrangements[k + 1][o].translation().x());
    EXPECT_EQ(ends[k].pick, s.transfer.front());
    EXPECT_EQ(ends[k].place, s.transfer.back());
    q = s.transfer.back();
  }
}

TEST(Search, ExtendMovesEveryObjectTowardsTheTarget) {
  Fixture f(line({0, 1}), line({2, 3}));
  const Search::ExtendResult r = f.search.extend(true, 0, line({5, 6}), std::nullopt);
  EXPECT_EQ(r.status, Search::ExtendStatus::Advanced);
  EXPECT_TRUE(approxEqual(f.search.startTree()[r.vertex].arrangement, line({5, 6}), 1e-12));
  EXPECT_EQ(f.search.startTree().size(), 3u);
  EXPECT_EQ(f.search.counts().extends, 1u);
  EXPECT_EQ(f.search.counts().edges, 2u);
  EXPECT_EQ(f.search.counts().moves, 2u);
  // The start tree's root has q_start: the first edge has its TRANSIT from there.
  EXPECT_EQ(f.search.startTree()[1].edge.transit.front(), conf(-1));
}

TEST(Search, ExtendIsTrappedWhenEveryMoveCollides) {
  Fixture f(line({0, 1}), line({2, 3}));
  const Search::ExtendResult r = f.search.extend(true, 0, line({1, 0}), std::nullopt);  // swap
  EXPECT_EQ(r.status, Search::ExtendStatus::Trapped);
  EXPECT_EQ(r.vertex, 0);
  EXPECT_EQ(f.search.startTree().size(), 1u);
  EXPECT_EQ(f.search.counts().collisions, 2u);
  EXPECT_EQ(f.search.counts().edges, 0u);
  EXPECT_EQ(f.world.grasp_queries, 0);  // CollisionFree first, cheapest first
}

TEST(Search, EachFailedMoveIsCountedOnce) {
  Fixture f(line({0, 1}), line({2, 3}));
  f.world.unreachable = {0};
  f.world.transit_fails = 1;  // object 1's TRANSIT from q_start, whichever moves first
  const Search::ExtendResult r = f.search.extend(true, 0, line({5, 6}), std::nullopt);
  EXPECT_EQ(r.status, Search::ExtendStatus::Trapped);
  const SearchCounts& c = f.search.counts();
  EXPECT_EQ(c.moves, 2u);
  EXPECT_EQ(c.no_ik, 1u);
  EXPECT_EQ(c.no_grasp, 1u);
  EXPECT_EQ(c.no_motion, 1u);
  EXPECT_EQ(c.moves, c.collisions + c.unstable + c.no_grasp + c.no_motion + c.edges);
}

TEST(Search, ConnectJoinsTheOtherTreesVertex) {
  Fixture f(line({0, 1}), line({3, 4}));
  const std::optional<Search::Connection> c = f.search.connect(false, 0);  // goal tree -> start
  ASSERT_TRUE(c);
  EXPECT_EQ(c->tree, &f.search.goalTree());
  EXPECT_EQ(c->target, 0);
  EXPECT_TRUE(approxEqual(c->next, line({0, 1}), 1e-12));
  // The joining move's TRANSIT links q' to PrecedingConf(α') = q_start.
  ASSERT_EQ(c->link.size(), 2u);
  EXPECT_EQ(c->link.back(), conf(-1));
}

TEST(Search, ConnectStopsWhenTrapped) {
  Fixture f(line({0, 1}), line({1, 0}));
  EXPECT_FALSE(f.search.connect(false, 0));  // a swap needs a third place
}

TEST(Search, RunFindsAPlanThroughBothTreesAndItsPathIsContinuous) {
  // A swap: every object must go aside first. The samples offer room to do so.
  Fixture f(line({0, 1}), line({1, 0}));
  const bool found = f.search.run(fromList(
      {line({5, 6}), line({7, 1}), line({0, 8}), line({9, 10}), line({2, 3}), line({4, 0})}));
  ASSERT_TRUE(found);
  std::vector<Search::StepEnds> ends;
  const Plan plan = f.search.path(ends);
  expectConnectedPlan(plan, ends, line({0, 1}), line({1, 0}));
  EXPECT_GE(plan.steps.size(), 3u);  // a swap takes at least three moves
}

TEST(Search, RunGivesUpWhenTheSamplesEnd) {
  Fixture f(line({0, 1}), line({1, 0}));
  EXPECT_FALSE(f.search.run(fromList({})));
  EXPECT_EQ(f.search.counts().samples, 0u);
}

TEST(Search, RunEndsAtOnceWhenStopped) {
  const ompl::base::PlannerTerminationCondition stopped(
      ompl::base::plannerAlwaysTerminatingCondition());
  Fixture f(line({0, 1}), line({2, 3}), 1, stopped);
  EXPECT_FALSE(f.search.run(fromList({line({5, 6})})));
  EXPECT_EQ(f.search.counts().extends, 0u);
}

TEST(Search, TheSameSeedGivesTheSameSearch) {
  const std::vector<Arrangement> samples = {line({5, 6}),  line({7, 1}), line({0, 8}),
                                            line({9, 10}), line({2, 3}), line({4, 0})};
  std::map<std::uint64_t, std::vector<int>> objects;
  for (const std::uint64_t seed : {3, 3, 4}) {
    Fixture f(line({0, 1}), line({1, 0}), seed);
    ASSERT_TRUE(f.search.run(fromList(samples)));
    std::vector<Search::StepEnds> ends;
    std::vector<int> moved;
    for (const PlanStep& s : f.search.path(ends).steps) moved.push_back(s.object);
    if (objects.count(seed)) {
      EXPECT_EQ(objects[seed], moved) << "seed " << seed;
    }
    objects[seed] = moved;
  }
}

}  // namespace
}  // namespace sast
