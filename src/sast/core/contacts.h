// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>

namespace sast {

/// The most contacts DART may report in one collision query of a world of `bodies` movable
/// bodies, for its CollisionOption::maxNumContacts. DART's default, 1000, silently drops the
/// contacts beyond it: with more than 250 boxes resting on a table (4 contacts each) the others
/// fell through it. Box-box pairs give at most 8 contacts, and a body touches only a few others.
inline std::size_t contactBound(std::size_t bodies) { return 64 * (bodies + 16); }

}  // namespace sast
