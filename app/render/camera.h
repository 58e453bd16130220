// The camera on the host: the basis and the per-frame constants for the shader
// (shaders/camera_ray.glsl). A ray through the image-plane point (cx, cy), with cx, cy in
// [-tan(fov_y / 2), tan(fov_y / 2)] (cx times the aspect), goes along cx * right + cy * up + forward.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "shaders/gpu_types.h"
#include "scene/scene.h"

namespace hart {

struct CameraBasis {
    glm::vec3 right;   // unit: the image's +x; cross(F, up) normalized, or the paper's cross(up, F) when mirrored
    glm::vec3 up;      // unit: the image's +y
    glm::vec3 forward; // the view direction at the camera's focal length
};

CameraBasis cameraBasis(const Camera& camera);

// tan of half the vertical field of view the image shows: tan(fov_y / 2) / focal length.
float tanHalfViewAngle(const Camera& camera);

gpu::FrameParams makeFrameParams(const Scene& scene, const Camera& camera, std::uint32_t width, std::uint32_t height);

} // namespace hart
