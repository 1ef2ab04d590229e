// SPDX-License-Identifier: BSD-3-Clause
#include "sast/planner/tree.h"

namespace sast {

ArrangementTree::ArrangementTree(Arrangement root, std::optional<JointVector> root_conf,
                                 std::vector<Symmetry> symmetries)
    : root_conf_(std::move(root_conf)), symmetries_(std::move(symmetries)) {
  if (symmetries_.empty()) symmetries_.assign(root.size(), Symmetry::None);
  gnat_.setDistanceFunction([this](int a, int b) {
    const Arrangement& x = a < 0 ? *query_ : vertices_[static_cast<std::size_t>(a)].arrangement;
    const Arrangement& y = b < 0 ? *query_ : vertices_[static_cast<std::size_t>(b)].arrangement;
    return arrangementDistance(symmetries_, x, y);
  });
  TreeVertex v;
  v.stable_without.assign(root.size(), -1);
  v.arrangement = std::move(root);
  vertices_.push_back(std::move(v));
  gnat_.add(0);
}

int ArrangementTree::add(Arrangement a, int parent, TreeEdge edge) {
  TreeVertex v;
  v.stable_without.assign(a.size(), -1);
  v.arrangement = std::move(a);
  v.parent = parent;
  v.edge = std::move(edge);
  vertices_.push_back(std::move(v));
  const int index = static_cast<int>(vertices_.size()) - 1;
  gnat_.add(index);
  return index;
}

int ArrangementTree::nearest(const Arrangement& a) const {
  query_ = &a;
  const int index = gnat_.nearest(-1);
  query_ = nullptr;
  return index;
}

std::optional<JointVector> ArrangementTree::precedingConf(int i) const {
  const TreeVertex& v = (*this)[i];
  if (v.parent < 0) return root_conf_;
  return v.edge.place;
}

std::vector<int> ArrangementTree::pathToRoot(int i) const {
  std::vector<int> path;
  for (; i >= 0; i = (*this)[i].parent) path.push_back(i);
  return path;
}

}  // namespace sast
