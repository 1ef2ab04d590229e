// SPDX-License-Identifier: BSD-3-Clause
// The HTML replay: one self-contained page (scene data + the bundled three.js viewer of web/)
// that shows a problem and animates a plan, offline from disk.
#pragma once

#include <string>

#include "sast/core/problem.h"

namespace sast {

/// The viewer's scene data as JSON (format "sast-view/1"): obstacles and objects with their
/// shapes, the arrangements, and frames. A frame names its arrangement, its step (-1 when there is
/// none) and its phase ("start" and "goal" for the two frames of a problem-only view).
std::string sceneJson(const Problem& problem);

/// The whole HTML page: sceneJson() and the viewer script, needing no network.
std::string htmlView(const Problem& problem);

/// Writes htmlView() to `path` atomically; throws InputError when it cannot be written.
void saveHtmlView(const Problem& problem, const std::string& path);

}  // namespace sast
