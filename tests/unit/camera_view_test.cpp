// What a scene file's camera means, rendered on the device (lavapipe in CI, validation on): fov_y
// is the true vertical field of view whatever the length of forward or look_at - position, +x
// appears on the image's right, "mirrored" flips the image left to right, and "focal_length"
// narrows the view as the paper's |F| did. Cameras are read from JSON text, as a file gives them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/gpu_context.h"
#include "render/renderer.h"
#include "render/scene_setup.h"
#include "scene/scene_json.h"

namespace hart {
namespace {

// A scene of one unit sphere at centre, seen by the camera given as a scene file's camera object.
Scene sphereScene(const std::string& cameraJson, const std::string& centre) {
    return parseScene(R"({"cameras": [)" + cameraJson + R"(], "objects": [{"type": "sphere", "params": [1], "position": )" + centre + "}]}",
                      "camera_view_test.json");
}

// The pixels of a W x H image that hit something, row-major.
struct HitMask {
    std::uint32_t width = 0, height = 0;
    std::vector<bool> hit;

    std::size_t count() const { return static_cast<std::size_t>(std::count(hit.begin(), hit.end(), true)); }
    bool at(std::uint32_t x, std::uint32_t y) const { return hit[std::size_t{y} * width + x]; }
    // Hits whose pixel centre lies left of (or above) the image's middle line.
    std::size_t leftOfCentre() const { return countWhere([&](std::uint32_t x, std::uint32_t) { return 2 * x + 1 < width; }); }
    std::size_t rightOfCentre() const { return countWhere([&](std::uint32_t x, std::uint32_t) { return 2 * x + 1 > width; }); }
    std::size_t aboveCentre() const { return countWhere([&](std::uint32_t, std::uint32_t y) { return 2 * y + 1 < height; }); }
    std::size_t belowCentre() const { return countWhere([&](std::uint32_t, std::uint32_t y) { return 2 * y + 1 > height; }); }
    // The hits' centroid in pixels, from the image's centre (x right, y down).
    glm::dvec2 centroidFromCentre() const {
        glm::dvec2 sum(0.0);
        for (std::uint32_t y = 0; y < height; ++y) {
            for (std::uint32_t x = 0; x < width; ++x) {
                if (at(x, y)) sum += glm::dvec2(x + 0.5, y + 0.5);
            }
        }
        return sum / static_cast<double>(count()) - glm::dvec2(width, height) * 0.5;
    }

private:
    template <class Where>
    std::size_t countWhere(Where where) const {
        std::size_t n = 0;
        for (std::uint32_t y = 0; y < height; ++y) {
            for (std::uint32_t x = 0; x < width; ++x) n += at(x, y) && where(x, y) ? 1u : 0u;
        }
        return n;
    }
};

class CameraViewTest : public ::testing::Test {
protected:
    void TearDown() override { EXPECT_EQ(gpu.validationMessages(), 0u) << "validation messages were printed above"; }

    HitMask hits(const Scene& scene, std::uint32_t width, std::uint32_t height) {
        Renderer renderer(gpu, scene, computeObjectBounds(scene, BoundEstimator::Auto, gpu));
        const FrameResult frame = renderer.render(scene.cameras.at(0), width, height, {.recordCost = true});
        HitMask mask{width, height, {}};
        for (const gpu::PixelCost& cost : frame.costs) mask.hit.push_back((cost.flags & gpu::kCostHit) != 0u);
        return mask;
    }

    GpuContext gpu{GpuContextOptions{}};
};

// A unit sphere at distance d, at the image's centre (where its projection is a circle), seen
// under the angular radius asin(1 / d): on the image plane at unit distance a disc of radius
// tan(asin(1 / d)), which tanHalfView (the image's half-height there) spans height / 2 pixels of.
double expectedDiscPixels(double distance, double tanHalfView, std::uint32_t height) {
    const double radiusPixels = std::tan(std::asin(1.0 / distance)) / tanHalfView * height / 2.0;
    return M_PI * radiusPixels * radiusPixels;
}

double tanHalfDegrees(double degrees) { return std::tan(degrees * M_PI / 360.0); }

// look_at - position is (0, -2.4, -3.2), 4 long: the paper's camera would have taken that length
// as its focal length and seen a quarter of fov_y's view.
constexpr const char* kLookAtCentre = R"("position": [1, 2.9, 1.2], "look_at": [1, 0.5, -2])";
constexpr const char* kSphereCentre = "[1, 0.5, -2]";
constexpr double kSphereDistance = 4.0;

class CameraFieldOfView : public CameraViewTest, public ::testing::WithParamInterface<int> {};

TEST_P(CameraFieldOfView, UnitSphereCoversTheAnalyticDisc) {
    const int fovY = GetParam();
    const Scene scene = sphereScene(R"({"name": "c", )" + std::string(kLookAtCentre) + R"(, "fov_y": )" + std::to_string(fovY) + "}",
                                    kSphereCentre);
    const std::uint32_t size = 300;
    const HitMask mask = hits(scene, size, size);
    const double expected = expectedDiscPixels(kSphereDistance, tanHalfDegrees(fovY), size);
    EXPECT_NEAR(static_cast<double>(mask.count()), expected, 0.01 * expected) << "fov_y " << fovY << ": closed form " << expected;
    const glm::dvec2 centroid = mask.centroidFromCentre();
    EXPECT_NEAR(centroid.x, 0.0, 0.5) << "look_at is the image's centre";
    EXPECT_NEAR(centroid.y, 0.0, 0.5);
}

INSTANTIATE_TEST_SUITE_P(ThirtySixtyNinety, CameraFieldOfView, ::testing::Values(30, 60, 90));

// forward gives a direction only: any length shows the same image.
TEST_F(CameraViewTest, ForwardsLengthDoesNotChangeTheImage) {
    const std::string start = R"({"name": "c", "position": [0.3, 0.2, 5], "fov_y": 50, "forward": )";
    const HitMask unit = hits(sphereScene(start + "[0, 0, -1]}", "[0, 0, 0]"), 96, 64);
    const HitMask longer = hits(sphereScene(start + "[0, 0, -7.5]}", "[0, 0, 0]"), 96, 64);
    EXPECT_GT(unit.count(), 100u);
    EXPECT_EQ(unit.hit, longer.hit);
}

// Looking down -z with up +y: an object at +x is on the image's right, one at +y at its top.
TEST_F(CameraViewTest, PlusXIsOnTheRightAndPlusYAtTheTop) {
    const std::string camera = R"({"name": "c", "position": [0, 0, 8], "forward": [0, 0, -1], "fov_y": 60})";
    const HitMask plusX = hits(sphereScene(camera, "[2, 0, 0]"), 160, 120);
    EXPECT_GT(plusX.count(), 200u);
    EXPECT_EQ(plusX.rightOfCentre(), plusX.count());
    EXPECT_NEAR(static_cast<double>(plusX.aboveCentre()), static_cast<double>(plusX.belowCentre()), 4.0) << "on the middle row";
    const HitMask plusY = hits(sphereScene(camera, "[0, 2, 0]"), 160, 120);
    EXPECT_GT(plusY.count(), 200u);
    EXPECT_EQ(plusY.aboveCentre(), plusY.count());
    EXPECT_NEAR(static_cast<double>(plusY.leftOfCentre()), static_cast<double>(plusY.rightOfCentre()), 4.0) << "on the middle column";
}

// mirrored: the paper's basis shows the same view flipped left to right.
TEST_F(CameraViewTest, MirroredPutsPlusXOnTheLeft) {
    const std::string position = R"({"name": "c", "position": [0, 0, 8], "forward": [0, 0, -1], "fov_y": 60)";
    const HitMask plain = hits(sphereScene(position + "}", "[2, 1.5, 0]"), 160, 120);
    const HitMask mirrored = hits(sphereScene(position + R"(, "mirrored": true})", "[2, 1.5, 0]"), 160, 120);
    EXPECT_GT(mirrored.count(), 200u);
    EXPECT_EQ(mirrored.leftOfCentre(), mirrored.count());
    EXPECT_EQ(mirrored.aboveCentre(), mirrored.count()) << "up is not flipped";
    std::size_t differing = 0;
    for (std::uint32_t y = 0; y < plain.height; ++y) {
        for (std::uint32_t x = 0; x < plain.width; ++x) differing += plain.at(x, y) != mirrored.at(plain.width - 1 - x, y) ? 1u : 0u;
    }
    EXPECT_LE(differing, 4u) << "pixel centres mirror exactly; only rounding on the outline may differ";
}

// focal_length L puts the image plane of half-height tan(fov_y / 2) at distance L, as the paper's
// |F| did: the view's half-height becomes tan(fov_y / 2) / L, and the disc's area L squared times.
TEST_F(CameraViewTest, FocalLengthScalesTheView) {
    const std::uint32_t size = 240;
    for (const double focalLength : {0.5, 1.078193, 2.0}) {
        char field[64];
        std::snprintf(field, sizeof field, R"(, "focal_length": %.7g})", focalLength);
        const Scene scene = sphereScene(R"({"name": "c", )" + std::string(kLookAtCentre) + R"(, "fov_y": 60)" + field, kSphereCentre);
        const HitMask mask = hits(scene, size, size);
        const double expected = expectedDiscPixels(kSphereDistance, tanHalfDegrees(60.0) / focalLength, size);
        EXPECT_NEAR(static_cast<double>(mask.count()), expected, 0.01 * expected) << "focal length " << focalLength;
    }
}

// The paper's camera as hart-scenegen writes it (focal length |F|, mirrored) and the same view
// given by its true field of view, 2 atan(tan(45 deg) / |F|), show the same disc, mirrored.
TEST_F(CameraViewTest, PapersFocalLengthIsANarrowerFieldOfView) {
    const double length = std::sqrt(0.35 * 0.35 + 0.2 * 0.2 + 1.0);
    const double trueFov = 2.0 * std::atan(1.0 / length) * 180.0 / M_PI; // about 85.7
    char trueCamera[160];
    std::snprintf(trueCamera, sizeof trueCamera, R"({"name": "c", "position": [0.35, 0.2, 5], "forward": [-0.35, -0.2, -1], "fov_y": %.9g})",
                  trueFov);
    const std::string paperCamera =
        R"({"name": "c", "position": [0.35, 0.2, 5], "forward": [-0.35, -0.2, -1], "fov_y": 90, "focal_length": 1.078193, "mirrored": true})";
    const HitMask paper = hits(sphereScene(paperCamera, "[-1.4, -0.8, 0]"), 128, 128);
    const HitMask plain = hits(sphereScene(trueCamera, "[-1.4, -0.8, 0]"), 128, 128);
    EXPECT_GT(paper.count(), 500u);
    EXPECT_NEAR(static_cast<double>(paper.count()), static_cast<double>(plain.count()), 8.0);
    std::size_t differing = 0;
    for (std::uint32_t y = 0; y < paper.height; ++y) {
        for (std::uint32_t x = 0; x < paper.width; ++x) differing += paper.at(x, y) != plain.at(paper.width - 1 - x, y) ? 1u : 0u;
    }
    EXPECT_LE(differing, 16u);
}

} // namespace
} // namespace hart
