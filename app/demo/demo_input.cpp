#include "demo/demo_input.h"

#include <array>

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h> // key codes: ImGui 1.86's GLFW backend indexes io.KeysDown by them too

namespace hart {
namespace {

constexpr float kRadiansPerPixel = 0.005f;
constexpr float kFastFactor = 4.0f;

constexpr std::array kBindings{
    KeyBinding{"left drag", "orbit around the point ahead"},
    KeyBinding{"middle drag, shift + left drag", "pan"},
    KeyBinding{"wheel", "zoom towards the point ahead"},
    KeyBinding{"right drag", "look around (fly)"},
    KeyBinding{"W A S D, Q E", "fly forward, left, back, right, down, up (shift: faster)"},
    KeyBinding{"C, shift + C", "next, previous named camera"},
    KeyBinding{"R", "back to the named camera"},
    KeyBinding{"V", "print the camera as a scene-file camera line (stdout and overlay)"},
    KeyBinding{"P", "screenshot of the trace (no overlay): <scene>_shot_<N>.png"},
    KeyBinding{"O", "start or stop recording every frame's trace: <scene>_rec<N>_0000.png ..."},
    KeyBinding{"H", "hide or show the overlay"},
    KeyBinding{"Esc", "quit"},
};

bool held(int key) { return ImGui::IsKeyDown(key); }

} // namespace

std::span<const KeyBinding> keyBindings() { return kBindings; }

std::string keyHelpText() {
    std::string text = "Keys and mouse:\n";
    for (const KeyBinding& b : kBindings) {
        std::string keys = b.keys;
        keys.resize(32, ' ');
        text += "  " + keys + b.action + "\n";
    }
    return text;
}

KeyActions keyActions(std::span<const KeyPress> presses) {
    KeyActions actions;
    if (ImGui::GetIO().WantCaptureKeyboard) return actions;
    for (const KeyPress& p : presses) {
        const bool shift = (p.mods & GLFW_MOD_SHIFT) != 0;
        switch (p.key) {
        case GLFW_KEY_C: (shift ? actions.previousCamera : actions.nextCamera) = true; break;
        case GLFW_KEY_R: actions.resetCamera = true; break;
        case GLFW_KEY_V: actions.printCamera = true; break;
        case GLFW_KEY_P: actions.screenshot = true; break;
        case GLFW_KEY_H: actions.toggleOverlay = !actions.toggleOverlay; break;
        case GLFW_KEY_O: actions.toggleRecording = !actions.toggleRecording; break;
        case GLFW_KEY_ESCAPE: actions.quit = true; break;
        default: break;
        }
    }
    return actions;
}

bool applyCameraInput(CameraController& controller, float viewportHeight) {
    const ImGuiIO& io = ImGui::GetIO();
    bool moved = false;
    if (!io.WantCaptureMouse) {
        const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
        const bool dragging = delta != glm::vec2(0.0f) && io.MouseDelta.x > -1e6f; // ImGui marks an unknown position with -FLT_MAX
        const glm::vec2 turn(delta.x * kRadiansPerPixel, -delta.y * kRadiansPerPixel);
        if (dragging && (io.MouseDown[2] || (io.MouseDown[0] && io.KeyShift))) {
            controller.pan(delta, viewportHeight);
            moved = true;
        } else if (dragging && io.MouseDown[0]) {
            controller.orbit(turn);
            moved = true;
        } else if (dragging && io.MouseDown[1]) {
            controller.look(turn);
            moved = true;
        }
        if (io.MouseWheel != 0.0f) {
            controller.zoom(io.MouseWheel);
            moved = true;
        }
    }
    if (!io.WantCaptureKeyboard) {
        glm::vec3 move(0.0f);
        if (held(GLFW_KEY_W)) move.z += 1.0f;
        if (held(GLFW_KEY_S)) move.z -= 1.0f;
        if (held(GLFW_KEY_D)) move.x += 1.0f;
        if (held(GLFW_KEY_A)) move.x -= 1.0f;
        if (held(GLFW_KEY_E)) move.y += 1.0f;
        if (held(GLFW_KEY_Q)) move.y -= 1.0f;
        if (move != glm::vec3(0.0f)) {
            controller.fly(move * (io.KeyShift ? kFastFactor : 1.0f), io.DeltaTime);
            moved = true;
        }
    }
    return moved;
}

} // namespace hart
