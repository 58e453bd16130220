// The built-in motion of CSG leaves (SceneMotion): where the j-th leaf of a scene (counted over
// its groups in file order, depth first, as their programs list them) lies at a time, as an
// offset from where the file puts it. The direction and phase are a hash of j, so the same leaf
// moves the same way whatever acceleration, pruning or object order a run uses.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace hart {

// The leaf's offset in its group's frame, in units where the motion's amplitude is `reach`
// (amplitude / the group's scale): reach * sin(2 pi t / period + phase_j) * u_j, |u_j| = 1, so
// never longer than reach.
glm::vec3 leafMotionOffset(const SceneMotion& motion, float reach, std::uint32_t leaf, double seconds);

} // namespace hart
