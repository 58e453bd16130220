// Scene objects packed into the GPU layout of shaders/gpu_types.h.
#pragma once

#include <span>
#include <vector>

#include "gpu_types.h"
#include "scene.h"

namespace hart {

struct PackedParams {
    glm::vec4 a; // GpuObject.params0
    glm::vec4 b; // GpuObject.params1
};

// Scene-file parameters to what shaders/sdf_primitives.glsl primitiveDistance takes.
PackedParams packPrimitiveParams(PrimitiveType type, std::span<const float> params);

gpu::GpuObject packObject(const SceneObject& object);
std::vector<gpu::GpuObject> packObjects(const Scene& scene);

} // namespace hart
