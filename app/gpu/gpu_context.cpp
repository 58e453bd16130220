#include "gpu/gpu_context.h"

#include "gpu/fault_injection.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "gpu/device_selection.h"

namespace hart {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* log = static_cast<ValidationLog*>(user);
    log->count.fetch_add(1);
    const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    std::fprintf(stderr, "hart: validation %s: %s\n", level, data->pMessage);
    return VK_FALSE;
}

bool envFlag(const char* name) {
    const char* value = std::getenv(name);
    return value && *value && std::strcmp(value, "0") != 0;
}

bool hasLayer(const vk::raii::Context& context, const char* layer) {
    for (const vk::LayerProperties& p : context.enumerateInstanceLayerProperties()) {
        if (std::strcmp(p.layerName, layer) == 0) return true;
    }
    return false;
}

std::string versionString(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

int parseMesaMajor(const std::string& driverInfo) {
    const std::size_t at = driverInfo.find("Mesa ");
    if (at == std::string::npos) return 0;
    return std::atoi(driverInfo.c_str() + at + 5);
}

bool hasDeviceExtensions(const vk::raii::PhysicalDevice& device, const std::vector<std::string>& wanted) {
    const std::vector<vk::ExtensionProperties> available = device.enumerateDeviceExtensionProperties();
    for (const std::string& name : wanted) {
        bool found = false;
        for (const vk::ExtensionProperties& p : available) found = found || name == p.extensionName.data();
        if (!found) return false;
    }
    return true;
}

// A graphics queue family that also passes the options' filter, on a device with the options'
// extensions; nullopt when there is none.
std::optional<std::uint32_t> graphicsQueueFamily(const vk::raii::Instance& instance, const vk::raii::PhysicalDevice& device,
                                                 const GpuContextOptions& options) {
    if (!hasDeviceExtensions(device, options.deviceExtensions)) return std::nullopt;
    const std::vector<vk::QueueFamilyProperties> families = device.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size(); ++i) {
        if (!(families[i].queueFlags & vk::QueueFlagBits::eGraphics)) continue;
        if (!options.queueFamilyFilter || options.queueFamilyFilter(*instance, *device, i)) return i;
    }
    return std::nullopt;
}

} // namespace

GpuContext::GpuContext(const GpuContextOptions& options) {
    const bool validation = options.validation || envFlag("HART_VALIDATION");
    if (validation && !hasLayer(context, kValidationLayer)) {
        throw std::runtime_error("validation requested but VK_LAYER_KHRONOS_validation is not installed (vulkan-validationlayers)");
    }

    const vk::ApplicationInfo appInfo{.pApplicationName = "hart", .apiVersion = VK_API_VERSION_1_3};
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    for (const std::string& name : options.instanceExtensions) extensions.push_back(name.c_str());
    if (validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // Synchronization validation catches missing barriers, which lavapipe would forgive.
    const std::array enabledFeatures{vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
    const vk::ValidationFeaturesEXT validationFeatures{
        .enabledValidationFeatureCount = static_cast<std::uint32_t>(enabledFeatures.size()),
        .pEnabledValidationFeatures = enabledFeatures.data()};
    try {
        instance = vk::raii::Instance(context, vk::InstanceCreateInfo{
            .pNext = validation ? &validationFeatures : nullptr,
            .pApplicationInfo = &appInfo,
            .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
            .ppEnabledLayerNames = layers.data(),
            .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
            .ppEnabledExtensionNames = extensions.data()});
    } catch (const vk::IncompatibleDriverError&) {
        throw std::runtime_error("no Vulkan driver supports Vulkan 1.3 (install mesa-vulkan-drivers for lavapipe: tools/install-deps.sh)");
    }
    if (validation) {
        messenger = vk::raii::DebugUtilsMessengerEXT(instance, vk::DebugUtilsMessengerCreateInfoEXT{
            .messageSeverity = vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning | vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
            .messageType = vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral | vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation |
                           vk::DebugUtilsMessageTypeFlagBitsEXT::ePerformance,
            .pfnUserCallback = &onValidationMessage,
            .pUserData = validationLog.get()});
    }

    vk::raii::PhysicalDevices devices(instance);
    std::vector<DeviceCandidate> candidates;
    for (const vk::raii::PhysicalDevice& d : devices) {
        const vk::PhysicalDeviceProperties p = d.getProperties();
        candidates.push_back({p.deviceName.data(), p.deviceType, p.apiVersion, graphicsQueueFamily(instance, d, options).has_value()});
    }
    physicalDevice = std::move(devices[selectDevice(candidates, options.deviceSelector)]);
    queueFamily = *graphicsQueueFamily(instance, physicalDevice, options);

    const auto props = physicalDevice.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties,
                                                     vk::PhysicalDeviceVulkan11Properties>();
    const vk::PhysicalDeviceProperties& base = props.get<vk::PhysicalDeviceProperties2>().properties;
    const vk::PhysicalDeviceDriverProperties& driver = props.get<vk::PhysicalDeviceDriverProperties>();
    info.name = base.deviceName.data();
    info.driver = std::string(driver.driverName.data()) + " " + driver.driverInfo.data();
    info.apiVersion = versionString(base.apiVersion);
    info.isLavapipe = driver.driverID == vk::DriverId::eMesaLlvmpipe;
    info.mesaMajor = parseMesaMajor(driver.driverInfo.data());
    info.timestampPeriodNs = base.limits.timestampPeriod;
    info.timestampValidBits = physicalDevice.getQueueFamilyProperties()[queueFamily].timestampValidBits;
    info.maxStorageBufferRange = simulatedStorageBufferRange(base.limits.maxStorageBufferRange);
    info.minStorageBufferOffsetAlignment = base.limits.minStorageBufferOffsetAlignment;
    info.maxImageDimension2D = base.limits.maxImageDimension2D;
    const vk::PhysicalDeviceVulkan11Properties& vulkan11 = props.get<vk::PhysicalDeviceVulkan11Properties>();
    const vk::SubgroupFeatureFlags needed = vk::SubgroupFeatureFlagBits::eBallot | vk::SubgroupFeatureFlagBits::eVote;
    info.computeSubgroupBallotVote = (vulkan11.subgroupSupportedStages & vk::ShaderStageFlagBits::eCompute) &&
                                     (vulkan11.subgroupSupportedOperations & needed) == needed && !simulateMissingSubgroupOps();

    // A scene beyond one binding's maxStorageBufferRange is read through arrays of descriptors
    // that lanes index apart (shaders/scene_storage.glsl, the split build).
    const auto supported = physicalDevice.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features>();
    info.storageBufferArrayNonUniformIndexing = supported.get<vk::PhysicalDeviceVulkan12Features>().shaderStorageBufferArrayNonUniformIndexing;

    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queueInfo{.queueFamilyIndex = queueFamily, .queueCount = 1, .pQueuePriorities = &priority};
    // maintenance4: glslang targeting Vulkan 1.3 emits LocalSizeId for compute workgroup sizes.
    vk::PhysicalDeviceVulkan12Features features12{
        .shaderStorageBufferArrayNonUniformIndexing = info.storageBufferArrayNonUniformIndexing ? VK_TRUE : VK_FALSE};
    vk::PhysicalDeviceVulkan13Features features13{.pNext = &features12, .synchronization2 = VK_TRUE, .dynamicRendering = VK_TRUE,
                                                  .maintenance4 = VK_TRUE};
    const vk::PhysicalDeviceFeatures2 features{.pNext = &features13, .features = {.fragmentStoresAndAtomics = VK_TRUE}};
    std::vector<const char*> deviceExtensions;
    for (const std::string& name : options.deviceExtensions) deviceExtensions.push_back(name.c_str());
    device = vk::raii::Device(physicalDevice, vk::DeviceCreateInfo{
        .pNext = &features, .queueCreateInfoCount = 1, .pQueueCreateInfos = &queueInfo,
        .enabledExtensionCount = static_cast<std::uint32_t>(deviceExtensions.size()),
        .ppEnabledExtensionNames = deviceExtensions.data()});
    queue = vk::raii::Queue(device, queueFamily, 0);
    commandPool = vk::raii::CommandPool(device, vk::CommandPoolCreateInfo{
        .flags = vk::CommandPoolCreateFlagBits::eResetCommandBuffer, .queueFamilyIndex = queueFamily});
}

std::uint32_t GpuContext::memoryType(std::uint32_t typeBits, vk::MemoryPropertyFlags required,
                                     vk::MemoryPropertyFlags preferred) const {
    const vk::PhysicalDeviceMemoryProperties memory = physicalDevice.getMemoryProperties();
    std::optional<std::uint32_t> fallback;
    for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        if (!(typeBits & (1u << i))) continue;
        const vk::MemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (!fallback) fallback = i;
    }
    if (!fallback) throw std::runtime_error("no Vulkan memory type with the required properties");
    return *fallback;
}

vk::raii::CommandBuffer GpuContext::beginOneTime() const {
    vk::raii::CommandBuffers buffers(device, vk::CommandBufferAllocateInfo{
        .commandPool = *commandPool, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
    vk::raii::CommandBuffer commands = std::move(buffers.front());
    commands.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    return commands;
}

void GpuContext::submitAndWait(const vk::raii::CommandBuffer& commands, const vk::raii::Fence& fence, const char* what) const {
    try {
        simulateDeviceLoss();
        const vk::CommandBufferSubmitInfo commandInfo{.commandBuffer = *commands};
        queue.submit2(vk::SubmitInfo2{.commandBufferInfoCount = 1, .pCommandBufferInfos = &commandInfo}, *fence);
        if (device.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess) {
            throw std::runtime_error(std::string("timed out waiting for the GPU during ") + what);
        }
    } catch (const vk::DeviceLostError&) {
        // Nothing on this device can be used again; the caller's error path writes nothing.
        throw std::runtime_error(std::string("the Vulkan device was lost during ") + what +
                                 " (a driver crash, GPU reset or timeout); nothing from it was kept");
    }
}

std::string driverWarning(const DeviceInfo& info) {
    if (!info.isLavapipe || info.mesaMajor >= 25) return {};
    return "warning: " + info.driver + " is an old lavapipe: Mesa 25 (bookworm-backports) sphere-traces 2-17x faster; run tools/install-deps.sh";
}

} // namespace hart
