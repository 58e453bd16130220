#include "demo/window.h"

#include <stdexcept>
#include <utility>

#include <vulkan/vulkan.h> // before GLFW, which then declares glfwCreateWindowSurface
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hart {
namespace {

std::string lastGlfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

} // namespace

GlfwLibrary::GlfwLibrary() {
    if (!glfwInit()) {
        throw std::runtime_error("cannot open a window: " + lastGlfwError() + " (no display? headless, run under xvfb-run -a)");
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw std::runtime_error("cannot open a window: GLFW finds no Vulkan loader or no surface extension");
    }
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

std::vector<std::string> GlfwLibrary::requiredInstanceExtensions() {
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw std::runtime_error("cannot open a window: " + lastGlfwError());
    return {names, names + count};
}

bool GlfwLibrary::presentationSupport(vk::Instance instance, vk::PhysicalDevice device, std::uint32_t queueFamily) {
    return glfwGetPhysicalDevicePresentationSupport(instance, device, queueFamily) == GLFW_TRUE;
}

void GlfwLibrary::pollEvents() { glfwPollEvents(); }

void GlfwLibrary::waitEvents(double seconds) { glfwWaitEventsTimeout(seconds); }

Window::Window(const GlfwLibrary&, const std::string& title, std::uint32_t width, std::uint32_t height, bool visible) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height), title.c_str(), nullptr, nullptr);
    if (!window) throw std::runtime_error("cannot open a window: " + lastGlfwError());
    // Installed before the overlay's: ImGui's GLFW backend calls it from its own callback.
    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, &Window::onKey);
}

void Window::onKey(GLFWwindow* handle, int key, int, int action, int mods) {
    if (action != GLFW_PRESS) return;
    static_cast<Window*>(glfwGetWindowUserPointer(handle))->keyPresses.push_back({key, mods});
}

std::vector<KeyPress> Window::takeKeyPresses() { return std::exchange(keyPresses, {}); }

Window::~Window() { glfwDestroyWindow(window); }

vk::Extent2D Window::framebufferSize() const {
    int width = 0;
    int height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (glfwGetWindowAttrib(window, GLFW_ICONIFIED)) return {0, 0};
    return {static_cast<std::uint32_t>(width > 0 ? width : 0), static_cast<std::uint32_t>(height > 0 ? height : 0)};
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window) == GLFW_TRUE; }

void Window::requestClose() const { glfwSetWindowShouldClose(window, GLFW_TRUE); }

vk::raii::SurfaceKHR Window::createSurface(const vk::raii::Instance& instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult result = glfwCreateWindowSurface(*instance, window, nullptr, &surface);
    if (result != VK_SUCCESS) throw std::runtime_error("cannot create a Vulkan surface for the window: " + lastGlfwError());
    return vk::raii::SurfaceKHR(instance, surface);
}

} // namespace hart
