// Scene objects packed into the GPU layout of shaders/gpu_types.h.
#pragma once

#include <vector>

#include "gpu_types.h"
#include "scene.h"

namespace hart {

gpu::GpuObject packObject(const SceneObject& object);
std::vector<gpu::GpuObject> packObjects(const Scene& scene);

} // namespace hart
