// The paper's camera basis and frame constants, and device selection: host-only, no GPU.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "render/camera.h"
#include "gpu/device_selection.h"

namespace hart {
namespace {

TEST(CameraBasis, PaperForwardIsNotNormalized) {
    Camera camera{.name = "close", .position = {0.9f, 0.8f, 2.0f}, .forward = {-0.35f, -0.2f, -1.0f}, .fovYDegrees = 90.0f};
    const CameraBasis basis = cameraBasis(camera);
    // right = normalize(cross((0,1,0), F)) = normalize((-1, 0, 0.35))
    const float n = std::sqrt(1.0f + 0.35f * 0.35f);
    EXPECT_NEAR(basis.right.x, -1.0f / n, 1e-6f);
    EXPECT_NEAR(basis.right.y, 0.0f, 1e-6f);
    EXPECT_NEAR(basis.right.z, 0.35f / n, 1e-6f);
    EXPECT_NEAR(glm::length(basis.up), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(basis.up, basis.right), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(basis.up, basis.forward), 0.0f, 1e-6f);
    EXPECT_GT(basis.up.y, 0.9f);
    EXPECT_FLOAT_EQ(basis.forward.z, -1.0f); // kept as given
}

TEST(CameraBasis, FrameParamsCarryFovAspectAndMarch) {
    Scene scene;
    scene.objects.push_back({});
    scene.march = {.hitEpsilon = 0.002f, .maxDistance = 50.0f, .maxSteps = 123};
    Camera camera{.name = "c", .position = {1, 2, 3}, .forward = {0, 0, -2}, .fovYDegrees = 90.0f};
    const gpu::FrameParams f = makeFrameParams(scene, camera, 300, 150);
    EXPECT_NEAR(f.cameraOrigin.w, 1.0f, 1e-6f); // tan 45
    EXPECT_FLOAT_EQ(f.cameraRight.w, 2.0f);
    EXPECT_FLOAT_EQ(f.cameraForward.z, -2.0f);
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
