// The camera basis and frame constants (the true field of view, unmirrored; the paper's camera
// bit for bit), and device selection: host-only, no GPU.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "render/camera.h"
#include "gpu/device_selection.h"

namespace hart {
namespace {

// Looking down -z with up +y, the image's right is +x and its top +y: not mirrored.
TEST(CameraBasis, DefaultBasisSeesPlusXOnTheRight) {
    const Camera camera{.name = "c", .position = {0, 0, 5}, .forward = {0, 0, -3}, .fovYDegrees = 60.0f};
    const CameraBasis basis = cameraBasis(camera);
    EXPECT_EQ(basis.right, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(basis.up, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(basis.forward, glm::vec3(0.0f, 0.0f, -1.0f)) << "forward's length is not a focal length";
}

TEST(CameraBasis, DefaultBasisIsOrthonormalForAnyForwardLength) {
    for (const float length : {1e-18f, 0.25f, 1.0f, 7.0f, 1e18f}) {
        const Camera camera{.name = "c", .forward = glm::vec3(-0.35f, -0.2f, -1.0f) * length, .up = {0.0f, 2.0f, 0.1f}};
        const CameraBasis basis = cameraBasis(camera);
        EXPECT_NEAR(glm::length(basis.right), 1.0f, 1e-6f) << length;
        EXPECT_NEAR(glm::length(basis.up), 1.0f, 1e-6f) << length;
        EXPECT_NEAR(glm::length(basis.forward), 1.0f, 1e-6f) << length;
        EXPECT_NEAR(glm::dot(basis.right, basis.up), 0.0f, 1e-6f) << length;
        EXPECT_NEAR(glm::dot(basis.right, basis.forward), 0.0f, 1e-6f) << length;
        EXPECT_NEAR(glm::dot(basis.up, basis.forward), 0.0f, 1e-6f) << length;
        // (right, up, back) is right-handed: right x up = -forward.
        const glm::vec3 back = glm::cross(basis.right, basis.up);
        EXPECT_NEAR(glm::dot(back, basis.forward), -1.0f, 1e-6f) << length;
        EXPECT_GT(basis.up.y, 0.9f) << length;
    }
}

TEST(CameraBasis, FocalLengthScalesForwardOnly) {
    const Camera camera{.name = "c", .forward = {0, 0, -2}, .fovYDegrees = 60.0f, .focalLength = 2.5f};
    const CameraBasis basis = cameraBasis(camera);
    EXPECT_EQ(basis.forward, glm::vec3(0.0f, 0.0f, -2.5f));
    EXPECT_EQ(basis.right, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_NEAR(tanHalfViewAngle(camera), std::tan(glm::radians(30.0f)) / 2.5f, 1e-7f);
}

// The paper's camera as hart-scenegen writes it (focal length |F| in float, mirrored) reaches the
// device exactly as the paper's formulas give it: F unnormalized, right = normalize(cross(up, F)).
TEST(CameraBasis, PaperCameraGivesThePaperBasisBitForBit) {
    const glm::vec3 F{-0.35f, -0.2f, -1.0f};
    const glm::vec3 worldUp{0.0f, 1.0f, 0.0f};
    const Camera camera{.name = "close", .position = {0.9f, 0.8f, 2.0f}, .forward = F, .up = worldUp, .fovYDegrees = 90.0f,
                        .focalLength = glm::length(F), .mirrored = true};
    const CameraBasis basis = cameraBasis(camera);
    const glm::vec3 paperRight = glm::normalize(glm::cross(worldUp, F));
    const glm::vec3 paperUp = glm::normalize(glm::cross(F, paperRight));
    EXPECT_EQ(basis.forward, F);
    EXPECT_EQ(basis.right, paperRight);
    EXPECT_EQ(basis.up, paperUp);
    // right = normalize(cross((0,1,0), F)) = normalize((-1, 0, 0.35)): +x is on the image's left.
    const float n = std::sqrt(1.0f + 0.35f * 0.35f);
    EXPECT_NEAR(basis.right.x, -1.0f / n, 1e-6f);
    EXPECT_NEAR(basis.right.z, 0.35f / n, 1e-6f);
}

// Mirrored is the unmirrored image flipped left to right: the same up, the opposite right.
TEST(CameraBasis, MirroredFlipsRightOnly) {
    Camera camera{.name = "c", .forward = {0.3f, -0.4f, -1.0f}, .up = {0.1f, 1.0f, 0.0f}};
    const CameraBasis plain = cameraBasis(camera);
    camera.mirrored = true;
    const CameraBasis mirrored = cameraBasis(camera);
    for (glm::length_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(mirrored.right[i], -plain.right[i], 1e-6f);
        EXPECT_NEAR(mirrored.up[i], plain.up[i], 1e-6f);
        EXPECT_NEAR(mirrored.forward[i], plain.forward[i], 1e-6f);
    }
}

TEST(CameraBasis, FrameParamsCarryFovAspectAndMarch) {
    Scene scene;
    scene.objects.push_back({});
    scene.march = {.hitEpsilon = 0.002f, .maxDistance = 50.0f, .maxSteps = 123};
    Camera camera{.name = "c", .position = {1, 2, 3}, .forward = {0, 0, -2}, .fovYDegrees = 90.0f};
    const gpu::FrameParams f = makeFrameParams(scene, camera, 300, 150);
    EXPECT_NEAR(f.cameraOrigin.w, 1.0f, 1e-6f); // tan 45
    EXPECT_FLOAT_EQ(f.cameraRight.w, 2.0f);
    EXPECT_EQ(glm::vec3(f.cameraForward), glm::vec3(0.0f, 0.0f, -1.0f)); // at focal length 1
    EXPECT_FLOAT_EQ(f.march.x, 0.002f);
    EXPECT_FLOAT_EQ(f.march.y, 50.0f);
    EXPECT_EQ(f.sizes, glm::uvec4(300, 150, 1, 123));
}

std::vector<DeviceCandidate> machine() {
    return {{"llvmpipe (LLVM 15.0.6, 256 bits)", vk::PhysicalDeviceType::eCpu, VK_MAKE_API_VERSION(0, 1, 4, 0), true},
            {"Intel(R) UHD Graphics", vk::PhysicalDeviceType::eIntegratedGpu, VK_API_VERSION_1_3, true},
            {"NVIDIA H100", vk::PhysicalDeviceType::eDiscreteGpu, VK_API_VERSION_1_3, true},
            {"Old GPU", vk::PhysicalDeviceType::eDiscreteGpu, VK_API_VERSION_1_2, true}};
}

TEST(DeviceSelection, PrefersDiscreteThenIntegratedThenCpu) {
    auto devices = machine();
    EXPECT_EQ(selectDevice(devices, ""), 2u);
    devices.erase(devices.begin() + 2);
    EXPECT_EQ(selectDevice(devices, ""), 1u);
    devices.erase(devices.begin() + 1);
    EXPECT_EQ(selectDevice(devices, ""), 0u); // the 1.2 discrete GPU is skipped
}

TEST(DeviceSelection, ByIndexOrNameSubstring) {
    const auto devices = machine();
    EXPECT_EQ(selectDevice(devices, "0"), 0u);
    EXPECT_EQ(selectDevice(devices, "llvmpipe"), 0u);
    EXPECT_EQ(selectDevice(devices, "h100"), 2u);
}

TEST(DeviceSelection, BadSelectorsNameTheFlagAndListDevices) {
    const auto devices = machine();
    try {
        selectDevice(devices, "7");
        FAIL() << "index 7 accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("--device 7"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("2: NVIDIA H100"), std::string::npos) << e.what();
    }
    EXPECT_THROW(selectDevice(devices, "radeon"), std::runtime_error);
    EXPECT_THROW(selectDevice(devices, "old"), std::runtime_error); // below Vulkan 1.3
    EXPECT_THROW(selectDevice({}, ""), std::runtime_error);
}

} // namespace
} // namespace hart
