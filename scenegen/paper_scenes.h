// The nine scenes of the paper, exactly as it specifies them (shapes, parameters, cameras, image size).
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace hart {

// link, octahedron, box_frame, hex_prism, pyramid, mandelbulb, low, medium, high; each with
// cameras "close" and "normal".
std::vector<Scene> paperScenes();

// Writes paperScenes() as outDir/<name>.json (outDir created if missing) and returns those paths.
// All or nothing: a target that is a folder, or a failed write, throws before any target changes
// (atomic_file.h's PendingFile). Throws std::runtime_error naming the path.
std::vector<std::filesystem::path> writePaperScenes(const std::filesystem::path& outDir);

// The paper scene called name, or nullptr.
const Scene* findPaperScene(const std::vector<Scene>& scenes, std::string_view name);

} // namespace hart
