// The GLFW side of the demo: the library's lifetime, one resizable window, and what Vulkan needs
// from GLFW (instance extensions, presentation support, a surface).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

struct GLFWwindow;

namespace hart {

class GlfwLibrary {
public:
    GlfwLibrary(); // throws when there is no display or no Vulkan loader
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;

    static std::vector<std::string> requiredInstanceExtensions();
    static bool presentationSupport(vk::Instance instance, vk::PhysicalDevice device, std::uint32_t queueFamily);
    static void pollEvents();
    static void waitEvents(double seconds); // at most seconds, less when an event comes
};

// A key that went down, with its modifiers (GLFW codes).
struct KeyPress {
    int key;
    int mods;
};

class Window {
public:
    Window(const GlfwLibrary& glfw, const std::string& title, std::uint32_t width, std::uint32_t height, bool visible);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window; }
    vk::Extent2D framebufferSize() const; // 0 x 0 while minimized
    bool shouldClose() const;
    void requestClose() const;
    vk::raii::SurfaceKHR createSurface(const vk::raii::Instance& instance) const;

    // Keys pressed since the last call. Counted as events, so a tap shorter than a frame (a slow
    // trace) is not lost, as it would be in ImGui 1.86's key-state array.
    std::vector<KeyPress> takeKeyPresses();

private:
    static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);

    GLFWwindow* window = nullptr;
    std::vector<KeyPress> keyPresses;
};

} // namespace hart
