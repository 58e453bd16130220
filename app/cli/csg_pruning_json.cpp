#include "cli/csg_pruning_json.h"

namespace hart {

nlohmann::json csgGridJson(const Renderer& renderer) {
    const CsgPruningStats& s = renderer.csgPruningStats();
    if (s.cells == 0) return nullptr;
    return {{"cells", s.cells},           {"split_cells", s.splitCells}, {"empty_cells", s.emptyCells}, {"programs", s.programs},
            {"words", s.words},           {"mean_leaves", s.meanLeaves}, {"max_leaves", s.maxLeaves},
            {"whole_leaves", s.fullLeaves}, {"target_cells", s.targetCells}, {"build_ms", renderer.csgPruningMs()}};
}

} // namespace hart
