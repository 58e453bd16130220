#include "accel/csg_motion.h"

#include "scene/leaf_motion.h"

namespace hart {

void moveCsgLeaves(std::span<const MovingCsgLeaf> leaves, const SceneMotion& motion, double seconds, gpu::GpuCsgNode* records) {
    for (const MovingCsgLeaf& leaf : leaves) {
        // The leaf moved by d in its group's frame: p_leaf = L (p - d) + offset, so each row's w loses dot(row, d).
        const glm::vec3 d = leafMotionOffset(motion, leaf.reach, leaf.leaf, seconds);
        gpu::GpuCsgNode& record = records[leaf.record];
        record.toLeaf0.w = leaf.rows[0].w - glm::dot(glm::vec3(leaf.rows[0]), d);
        record.toLeaf1.w = leaf.rows[1].w - glm::dot(glm::vec3(leaf.rows[1]), d);
        record.toLeaf2.w = leaf.rows[2].w - glm::dot(glm::vec3(leaf.rows[2]), d);
    }
}

} // namespace hart
