// The distance probe evaluates the renderer's own GLSL distance functions on the device.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "accel/distance_probe.h"

namespace hart {
namespace {

class DistanceProbeTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u); }
    GpuContext gpu{GpuContextOptions{}};
    DistanceProbe probe{gpu};
};

TEST_F(DistanceProbeTest, SphereAndBoxDistancesAreExact) {
    const std::vector<glm::vec3> points{{0, 0, 0}, {2, 0, 0}, {0, -3, 4}, {0.5f, 0.5f, 0.5f}};
    const std::vector<float> radius{1.5f};
    const std::vector<float> sphere = probe.primitiveDistances(PrimitiveType::Sphere, radius, points);
    ASSERT_EQ(sphere.size(), points.size());
    EXPECT_FLOAT_EQ(sphere[0], -1.5f);
    EXPECT_FLOAT_EQ(sphere[1], 0.5f);
    EXPECT_FLOAT_EQ(sphere[2], 3.5f);

    const std::vector<float> halfExtents{1.0f, 2.0f, 3.0f};
    const std::vector<float> box = probe.primitiveDistances(PrimitiveType::Box, halfExtents, points);
    EXPECT_FLOAT_EQ(box[0], -1.0f);  // nearest face x = 1
    EXPECT_FLOAT_EQ(box[1], 1.0f);
    EXPECT_FLOAT_EQ(box[2], std::sqrt(1.0f + 1.0f)); // corner region: (0, -1, 1) away
}

TEST_F(DistanceProbeTest, ManyPointsInOneBatch) {
    std::vector<glm::vec3> points;
    for (int i = 0; i < 100000; ++i) points.push_back({float(i) * 0.001f, 0.0f, 0.0f});
    const std::vector<float> r{0.25f};
    const std::vector<float> d = probe.primitiveDistances(PrimitiveType::Sphere, r, points);
    ASSERT_EQ(d.size(), points.size());
    for (std::size_t i = 0; i < points.size(); i += 997) EXPECT_NEAR(d[i], points[i].x - 0.25f, 1e-6f) << i;
}

TEST_F(DistanceProbeTest, ConeTakesItsAngleInDegrees) {
    // 45 degree half angle, height 1: the base rim is at radius 1, y = -1.
    const std::vector<float> params{45.0f, 1.0f};
    const std::vector<glm::vec3> points{{0, 0, 0}, {1, -1, 0}, {0, -2, 0}};
    const std::vector<float> d = probe.primitiveDistances(PrimitiveType::Cone, params, points);
    EXPECT_NEAR(d[0], 0.0f, 1e-6f); // apex
    EXPECT_NEAR(d[1], 0.0f, 1e-6f); // rim
    EXPECT_NEAR(d[2], 1.0f, 1e-6f); // below the base
}

} // namespace
} // namespace hart
