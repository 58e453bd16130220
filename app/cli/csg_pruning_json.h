// What render --stats and bench results say of a scene's CSG pruning grids (accel/csg_pruning.h).
#pragma once

#include <nlohmann/json.hpp>

#include "render/renderer.h"

namespace hart {

// {"cells" (not split, at either level), "split_cells", "empty_cells", "programs", "words",
// "mean_leaves", "max_leaves", "whole_leaves", "target_cells" (--csg-cells),
// "build_ms"} of the renderer's grids; null when it has none (no group, or pruning none).
nlohmann::json csgGridJson(const Renderer& renderer);

} // namespace hart
