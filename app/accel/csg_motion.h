// A moving scene's CSG leaves on the device (SceneMotion): which records move and how, and the
// rewrite of their translations for a time. Everything bounded or pruned was built for the
// motion's reach (groupBound, CsgPruningOptions::motionReach), so a frame of a moving scene
// rewrites three floats per leaf and nothing else.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shaders/gpu_types.h"

namespace hart {

struct MovingCsgLeaf {
    std::uint32_t record = 0;            // its record in the program buffer
    std::uint32_t leaf = 0;              // its ordinal over the scene's leaves (leafMotionOffset's j)
    float reach = 0.0f;                  // the motion's amplitude in its group's units
    std::array<glm::vec4, 3> rows{};     // its toLeaf rows as packed: where the file puts it
};

// Writes each leaf's toLeaf translations (the rows' w) for time `seconds` into records, the
// program buffer as packed (mapped memory: nothing else in it is read or written).
void moveCsgLeaves(std::span<const MovingCsgLeaf> leaves, const SceneMotion& motion, double seconds, gpu::GpuCsgNode* records);

} // namespace hart
