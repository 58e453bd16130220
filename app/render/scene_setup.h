// From a loaded scene to what the renderer needs: the acceleration settings applied, every
// object's early-out bound, and the BVH. Shared by hart render, hart bench and the demo.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/auto_bounds.h"
#include "accel/bvh_builder.h"
#include "gpu/gpu_context.h"
#include "accel/object_bounds.h"
#include "scene/scene.h"
#include "options/acceleration_options.h"
#include "render/trace_pipeline.h"

namespace hart {

struct PreparedScene {
    Scene scene;                      // with the overrides applied
    std::vector<ObjectBound> bounds;  // one per object, object space
    std::optional<FlatBvh> bvh;
    CsgPruning csgPruning = CsgPruning::Grid; // how CSG groups are evaluated (accel/csg_pruning.h)
    bool bvhLeftOut = false;          // --accel auto's BVH not built: the scene fits one leaf (AccelerationOptions::bvhByPreset)
    Traversal traversal = Traversal::Linear;
    double boundsMs = 0.0;            // estimating the bounds (analytic ones take microseconds)
    std::optional<AutoBoundsChoice> autoBounds; // what --bounds auto chose, and why
    double autoBoundsMs = 0.0;        // its counting renders
};

// --motion's amplitude on the scene (read from sceneFile). Throws UsageError where it would move
// nothing: a moving scene needs a CSG group, whose leaves are what moves.
void setSceneMotion(Scene& scene, double amplitude, const std::string& sceneFile);

// Throws UsageError where --csg-cells N (0: left out) is given for a scene (read from sceneFile)
// without a CSG group, so no grid for the cells to size. The count itself reaches the scene
// through AccelerationOptions::csgGridCells (prepareScene), at every reload too.
void checkCsgCellsFlag(const Scene& scene, unsigned cells, const std::string& sceneFile);

// `view` is what --bounds auto chooses for; it is needed only then.
// The BVH that ran: options.bvh, or none where prepareScene left --accel auto's out.
PreparedScene prepareScene(const Scene& scene, const AccelerationOptions& options, const GpuContext& gpu,
                           const CalibrationView& view = {});

} // namespace hart
