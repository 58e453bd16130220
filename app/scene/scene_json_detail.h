// What the scene-file reader and writer must spell alike; private to scene_json_read/_write.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "scene/scene.h"

namespace hart::scene_json_detail {

// The "bound" field's names, indexed by BoundKind's value.
inline constexpr std::array<std::string_view, 3> kBoundNames = {"none", "sphere", "box"};
static_assert(static_cast<std::size_t>(BoundKind::None) == 0 && static_cast<std::size_t>(BoundKind::Sphere) == 1 &&
              static_cast<std::size_t>(BoundKind::Box) == 2);

} // namespace hart::scene_json_detail
