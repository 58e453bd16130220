// How an object's Euler angles become a rotation; shared by bounds on the host and the renderer.
#pragma once

#include <glm/glm.hpp>

namespace hart {

// R = Rz * Ry * Rx for column vectors (p_world = R * p_object): the X rotation is applied first,
// then Y, then Z. Each is right-handed: a positive angle about +z turns +x towards +y.
glm::mat3 objectRotation(const glm::vec3& eulerDegrees);

} // namespace hart
