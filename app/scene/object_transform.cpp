#include "scene/object_transform.h"

#include <cmath>

namespace hart {

glm::mat3 objectRotation(const glm::vec3& eulerDegrees) {
    const glm::vec3 radians = glm::radians(eulerDegrees);
    const float cx = std::cos(radians.x), sx = std::sin(radians.x);
    const float cy = std::cos(radians.y), sy = std::sin(radians.y);
    const float cz = std::cos(radians.z), sz = std::sin(radians.z);
    // glm::mat3 takes columns.
    const glm::mat3 rx(1.0f, 0.0f, 0.0f, 0.0f, cx, sx, 0.0f, -sx, cx);
    const glm::mat3 ry(cy, 0.0f, -sy, 0.0f, 1.0f, 0.0f, sy, 0.0f, cy);
    const glm::mat3 rz(cz, sz, 0.0f, -sz, cz, 0.0f, 0.0f, 0.0f, 1.0f);
    return rz * ry * rx;
}

} // namespace hart
