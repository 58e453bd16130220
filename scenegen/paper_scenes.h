// The nine scenes of the paper, exactly as issue 2 specifies them.
#pragma once

#include <string_view>
#include <vector>

#include "scene.h"

namespace hart {

// link, octahedron, box_frame, hex_prism, pyramid, mandelbulb, low, medium, high; each with
// cameras "close" and "normal".
std::vector<Scene> paperScenes();

// The paper scene called name, or nullptr.
const Scene* findPaperScene(const std::vector<Scene>& scenes, std::string_view name);

} // namespace hart
