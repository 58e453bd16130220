// LipschitzPruning's scene files (Barbier, Sanchez et al., Eurographics 2025) as hart scenes: its
// binary CSG tree becomes nested groups (chains of one operator and blend radius folded into one
// group, which evaluates the same), every matrix is composed into its primitives as its loader
// composes them, and its primitives map onto hart's with its shader's definitions (the box onto
// bevel_box, with the loader's 8-bit bevels). What has no exact counterpart is refused by name.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace hart {

// LipschitzPruning's default view: an orbit camera at distance 3 in front of the origin, fov 90
// degrees; and the size its frame times were measured at.
inline constexpr std::uint32_t kLipschitzPruningWidth = 640;
inline constexpr std::uint32_t kLipschitzPruningHeight = 360;

// Throws SceneError as one line "sourceName: JSON.PATH: ..." naming the field it cannot map.
// The scene is validated as a hart scene file before it is returned.
Scene importLipschitzPruning(std::string_view jsonText, const std::string& sourceName);

} // namespace hart
