// SPDX-License-Identifier: BSD-3-Clause
// The benchmark problem families of the paper's Fig. 4 (Reverse, Transform, Rotate) and of
// ordinary objects (a plank, cans, a tray), generated from a seed. Layouts, ranges and which cube
// goes where: docs/problems.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sast/core/problem.h"

namespace sast {

/// The family names generate() accepts: the paper's "reverse", "transform", "rotate",
/// "plank", "cans", "tray" (ordinary objects) and "stacks" (any number of cubes).
const std::vector<std::string>& problemFamilies();
/// problemFamilies() as one line, separated by ", " (for help texts and error messages).
std::string problemFamilyList();

/// Reverse: a stack of 6 cubes (c0 bottom .. c5 top) re-stacked in reverse order on the same
/// base; the stack's x, y is random per seed.
Problem generateReverse(std::uint64_t seed);

/// Transform: a stack of 6 cubes into a 3-2-1 pyramid centred at the same place, on a table
/// covered with random tiles (thin boxes) that leave the structure's footprint flat.
Problem generateTransform(std::uint64_t seed);

/// Rotate: a 3-2-1 pyramid along one diagonal of the xy plane into one along the crossing
/// diagonal, sharing its centre, on a table covered with random bumps (half-buried spheres, square
/// posts).
Problem generateRotate(std::uint64_t seed);

/// Plank: a 16 x 5 x 3 cm plank lying across two cubes (under its ends) onto the table 10 cm
/// nearer the robot, the cubes on its ends.
Problem generatePlank(std::uint64_t seed);

/// Cans: a tower of three cans (r 3 cm, 8 cm tall; can0 at the bottom) rebuilt in reverse order
/// on the same spot.
Problem generateCans(std::uint64_t seed);
/// Tray: a 7 x 20 x 2 cm tray carrying a can carrying a cube, moved 12 cm along y (towards the
/// table's middle) with its load on it.
Problem generateTray(std::uint64_t seed);
/// The fewest and most cubes generateStacks() takes.
constexpr int kMinStackObjects = 2;
constexpr int kMaxStackObjects = 27;

/// Stacks: `objects` cubes in stacks of three (two stacks of two where three does not divide the
/// count) standing on a grid, three stacks to a row, each rebuilt in reverse order on its own
/// spot: the Reverse task at any scale. Its shortest plan has 2 x `objects` moves. Named
/// "stacks-N-seedS". Throws InputError unless kMinStackObjects <= objects <= kMaxStackObjects.
Problem generateStacks(std::uint64_t seed, int objects);

/// The problem of `family` (one of problemFamilies()) for `seed`, named "FAMILY-seedN" (stacks:
/// "stacks-N-seedS"). `objects`: the number of objects of "stacks" (0: 6); the other families
/// have a fixed number, and any other non-zero count is an InputError. The same family, seed and
/// count give the same problem (and problemToYaml() text) on every platform with IEEE doubles.
/// Throws InputError for an unknown family.
Problem generate(const std::string& family, std::uint64_t seed, int objects = 0);

}  // namespace sast
