#include "render/camera_orbit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/gtc/constants.hpp>

#include "scene/primitive_extent.h"

namespace hart {
namespace {

// v turned by angle about the unit axis k, right-handed (Rodrigues' formula).
glm::vec3 rotated(glm::vec3 v, float angle, glm::vec3 k) {
    const float c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0f - c);
}

} // namespace

glm::vec3 sceneBoundsCentre(const Scene& scene) {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(std::numeric_limits<float>::lowest());
    for (const SceneObject& object : scene.objects) {
        const Aabb box = worldAabb(object);
        lo = glm::min(lo, box.min);
        hi = glm::max(hi, box.max);
    }
    return scene.objects.empty() ? glm::vec3(0.0f) : 0.5f * (lo + hi);
}

std::vector<Camera> orbitCameras(const Camera& start, glm::vec3 centre, unsigned frames) {
    const glm::vec3 axis = glm::normalize(start.up);
    const glm::vec3 offset = start.position - centre;
    // The start's offset from the axis through centre: its length is the orbit's radius.
    const glm::vec3 radial = offset - glm::dot(offset, axis) * axis;
    const bool onAxis = glm::length(radial) <= 1e-6f * std::max(1.0f, glm::length(offset));
    std::vector<Camera> cameras;
    cameras.reserve(frames);
    for (unsigned i = 0; i < frames; ++i) {
        const float angle = glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(frames);
        Camera c = start;
        c.name = start.name + "_orbit_" + std::to_string(i);
        if (onAxis) {
            c.forward = rotated(start.forward, angle, axis); // no circle to fly: turn in place
        } else {
            c.position = centre + rotated(offset, angle, axis);
            c.forward = centre - c.position;
        }
        cameras.push_back(c);
    }
    return cameras;
}

} // namespace hart
