// Scene objects packed into the GPU layout of shaders/gpu_types.h.
#pragma once

#include <span>
#include <vector>

#include "shaders/gpu_types.h"
#include "accel/object_bounds.h"
#include "scene/scene.h"

namespace hart {

struct PackedParams {
    glm::vec4 a; // GpuObject.params0
    glm::vec4 b; // GpuObject.params1
};

// Scene-file parameters to what shaders/sdf_primitives.glsl primitiveDistance takes.
PackedParams packPrimitiveParams(PrimitiveType type, std::span<const float> params);

// bound: the object's early-out bound in object space; used when object.bound is not None.
gpu::GpuObject packObject(const SceneObject& object, const ObjectBound& bound);
// bounds: one per object, as computeObjectBounds returns them.
std::vector<gpu::GpuObject> packObjects(const Scene& scene, std::span<const ObjectBound> bounds);

} // namespace hart
