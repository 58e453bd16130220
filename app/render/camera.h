// The paper's camera model on the host: the basis and the per-frame constants for the shader.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "shaders/gpu_types.h"
#include "scene/scene.h"

namespace hart {

struct CameraBasis {
    glm::vec3 right;   // normalize(cross(up, F))
    glm::vec3 up;      // normalize(cross(F, right))
    glm::vec3 forward; // F as given, not normalized
};

CameraBasis cameraBasis(const Camera& camera);

gpu::FrameParams makeFrameParams(const Scene& scene, const Camera& camera, std::uint32_t width, std::uint32_t height);

} // namespace hart
