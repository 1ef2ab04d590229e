// SPDX-License-Identifier: BSD-3-Clause
// Robot: the pairs of links never checked against each other (the SRDF's disable_collisions).
#include <tinyxml2.h>

#include <dart/collision/CollisionFilter.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <filesystem>

#include "sast/core/error.h"
#include "sast/robot/robot.h"

namespace sast {

std::shared_ptr<dart::collision::BodyNodeCollisionFilter> Robot::selfCollisionFilter() const {
  auto filter = std::make_shared<dart::collision::BodyNodeCollisionFilter>();
  for (std::size_t b = 1; b < skel_->getNumBodyNodes(); ++b) {
    const auto* body = skel_->getBodyNode(b);
    if (body->getParentBodyNode())
      filter->addBodyNodePairToBlackList(body, body->getParentBodyNode());
  }
  for (const auto& [a, b] : neverCollidingPairs()) filter->addBodyNodePairToBlackList(a, b);
  return filter;
}

std::vector<std::pair<const dart::dynamics::BodyNode*, const dart::dynamics::BodyNode*>>
Robot::neverCollidingPairs() const {
  std::vector<std::pair<const dart::dynamics::BodyNode*, const dart::dynamics::BodyNode*>> out;
  for (const auto& [a, b] : never_colliding_)
    out.emplace_back(skel_->getBodyNode(a), skel_->getBodyNode(b));
  return out;
}

void Robot::readSrdf() {
  if (spec_.srdf.empty()) return;
  const std::string where = "robot.srdf: " + spec_.srdf + ": ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec_.srdf, ec))  // opening a FIFO would block
    throw InputError(where + "not a regular file");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(spec_.srdf.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(where + "cannot read it as XML (" +
                     std::string(doc.ErrorStr() ? doc.ErrorStr() : "unknown error") + ")");
  const auto* root = doc.FirstChildElement("robot");
  if (!root) throw InputError(where + "no <robot> element");
  for (const auto* e = root->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (!a || !b)
      throw InputError(where + "line " + std::to_string(e->GetLineNum()) +
                       ": disable_collisions needs link1 and link2");
    for (const char* link : {a, b})
      if (!skel_->getBodyNode(link))
        throw InputError(where + "line " + std::to_string(e->GetLineNum()) + ": no link '" + link +
                         "' in " + spec_.urdf);
    never_colliding_.emplace_back(a, b);
  }
}

}  // namespace sast
