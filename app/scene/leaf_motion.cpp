#include "scene/leaf_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hart {
namespace {

// splitmix32-style finaliser: consecutive leaves get unrelated bits.
std::uint32_t hashed(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float unitFloat(std::uint32_t bits) { return static_cast<float>(bits >> 8) / 16777216.0f; } // [0, 1)

} // namespace

glm::vec3 leafMotionOffset(const SceneMotion& motion, float reach, std::uint32_t leaf, double seconds) {
    if (!motion.moves() || !(reach > 0.0f)) return glm::vec3(0.0f);
    // A direction uniform on the sphere: z uniform in [-1, 1], the azimuth uniform.
    const float z = 2.0f * unitFloat(hashed(3u * leaf)) - 1.0f;
    const float azimuth = 2.0f * std::numbers::pi_v<float> * unitFloat(hashed(3u * leaf + 1u));
    const float ring = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const glm::vec3 direction(ring * std::cos(azimuth), ring * std::sin(azimuth), z);
    const double phase = 2.0 * std::numbers::pi * unitFloat(hashed(3u * leaf + 2u));
    const double turns = seconds / static_cast<double>(motion.periodSeconds);
    const double swing = std::sin(2.0 * std::numbers::pi * (turns - std::floor(turns)) + phase);
    // Rounding of |direction| may reach 1 + 2^-23: clamp the product so the offset never exceeds reach.
    const glm::vec3 offset = static_cast<float>(swing) * reach * direction;
    const float length = glm::length(offset);
    return length > reach ? offset * (reach / length) : offset;
}

} // namespace hart
