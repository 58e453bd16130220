#include "render/camera.h"

#include <cmath>

namespace hart {

CameraBasis cameraBasis(const Camera& camera) {
    // The image plane at the focal length: forward scaled to it. Where forward already has that
    // length in float (the paper's cameras: hart-scenegen writes focal_length = |F|), the factor
    // is exactly 1 and F reaches the device bit for bit.
    const glm::vec3 forward = camera.forward * (camera.focalLength / glm::length(camera.forward));
    if (camera.mirrored) {
        // The paper's basis, formula for formula: its images are mirrored (+x on the left).
        const glm::vec3 right = glm::normalize(glm::cross(camera.up, forward));
        const glm::vec3 up = glm::normalize(glm::cross(forward, right));
        return {right, up, forward};
    }
    // From unit vectors, so that neither a short forward nor a short up underflows the cross product.
    const glm::vec3 direction = glm::normalize(camera.forward);
    const glm::vec3 right = glm::normalize(glm::cross(direction, glm::normalize(camera.up)));
    const glm::vec3 up = glm::normalize(glm::cross(right, direction));
    return {right, up, forward};
}

float tanHalfViewAngle(const Camera& camera) {
    return std::tan(glm::radians(camera.fovYDegrees) * 0.5f) / camera.focalLength;
}

gpu::FrameParams makeFrameParams(const Scene& scene, const Camera& camera, std::uint32_t width, std::uint32_t height) {
    const CameraBasis basis = cameraBasis(camera);
    const float tanHalfFov = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    return gpu::FrameParams{
        .cameraOrigin = glm::vec4(camera.position, tanHalfFov),
        .cameraRight = glm::vec4(basis.right, aspect),
        .cameraUp = glm::vec4(basis.up, 0.0f),
        .cameraForward = glm::vec4(basis.forward, 0.0f),
        .background = glm::vec4(scene.background, 1.0f),
        .march = glm::vec4(scene.march.hitEpsilon, scene.march.maxDistance, scene.march.boundThreshold, scene.march.relaxation),
        .sizes = glm::uvec4(width, height, static_cast<std::uint32_t>(scene.objects.size()), scene.march.maxSteps),
        .band = glm::uvec4(0, height, 0, 0), // the whole image; the compute paths narrow it per dispatch
    };
}

} // namespace hart
