// SPDX-License-Identifier: BSD-3-Clause
// The search trees of SAST (Fig. 2 of the paper): vertices are valid arrangements, an edge
// (q, o, q') is a TRANSIT to q followed by a TRANSFER of o from q to q'.
#pragma once

#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <optional>
#include <vector>

#include "sast/core/joints.h"
#include "sast/core/pose.h"
#include "sast/core/symmetry.h"

namespace sast {

/// The edge (q, o, q') from a vertex's parent to the vertex, as found by Extend.
struct TreeEdge {
  int object = -1;     ///< o, the object moved
  Pose grasp;          ///< TCP pose in the object's frame, the same at q and q'
  JointVector pick;    ///< q: grasps o at its pose in the parent's arrangement
  JointVector place;   ///< q': grasps o at its pose in this vertex's arrangement
  JointPath transit;   ///< TRANSIT in the parent's arrangement, PrecedingConf(parent) -> q;
                       ///< empty when the parent has none or motions are not checked
  JointPath transfer;  ///< TRANSFER q -> q'; empty when motions are not checked
};

/// A tree vertex: a valid arrangement (Definition 2) and the edge from its parent.
struct TreeVertex {
  Arrangement arrangement;
  int parent = -1;  ///< -1 at the root
  TreeEdge edge;    ///< unused at the root
  /// Memo of Stable(arrangement \ o) per object o: -1 unknown, 0 false, 1 true.
  std::vector<signed char> stable_without;
};

/// An arrangement tree stored as an index-based vector, with OMPL's GNAT over the summed SE(3)
/// distance up to each object's symmetry (arrangementDistance) for GetNearest.
class ArrangementTree {
 public:
  /// A tree holding only `root`; `root_conf` is the robot configuration at the root
  /// (q_start for the start tree, none for the goal tree: no constraint there).
  /// `symmetries`: each object's (Problem::symmetries()); empty: none.
  ArrangementTree(Arrangement root, std::optional<JointVector> root_conf,
                  std::vector<Symmetry> symmetries = {});
  ArrangementTree(const ArrangementTree&) = delete;
  ArrangementTree& operator=(const ArrangementTree&) = delete;

  /// AddVertex + AddEdge: appends `a` as a child of `parent` reached by `edge`; its index.
  int add(Arrangement a, int parent, TreeEdge edge);
  /// GetNearest: the index of the vertex closest to `a` by arrangementDistance.
  int nearest(const Arrangement& a) const;

  /// Number of vertices.
  std::size_t size() const { return vertices_.size(); }
  /// Vertex `i`.
  const TreeVertex& operator[](int i) const { return vertices_[static_cast<std::size_t>(i)]; }
  TreeVertex& operator[](int i) { return vertices_[static_cast<std::size_t>(i)]; }

  /// PrecedingConf: the robot configuration at vertex `i` in the direction of execution that
  /// links it to the root: the root's configuration, otherwise q' of the vertex's edge (the
  /// configuration holding the moved object at its pose in this arrangement). In the start tree
  /// the robot arrives there; in the goal tree it leaves from there towards the goal.
  std::optional<JointVector> precedingConf(int i) const;

  /// Vertex indices from `i` up to the root, `i` first.
  std::vector<int> pathToRoot(int i) const;

 private:
  std::vector<TreeVertex> vertices_;
  std::optional<JointVector> root_conf_;
  std::vector<Symmetry> symmetries_;            ///< each object's, for the distance
  mutable const Arrangement* query_ = nullptr;  ///< the arrangement index -1 stands for
  ompl::NearestNeighborsGNAT<int> gnat_;
};

}  // namespace sast
