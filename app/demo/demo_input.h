// The demo's keys and mouse: one table for --help and the overlay, and what this frame's input
// asks for. Input the overlay is using (typing, dragging a slider) never reaches the camera.
#pragma once

#include <span>
#include <string>

#include "demo/camera_controller.h"
#include "demo/window.h"

namespace hart {

struct KeyBinding {
    const char* keys;
    const char* action;
};

std::span<const KeyBinding> keyBindings();
std::string keyHelpText(); // the table as lines, for --help

struct KeyActions {
    bool nextCamera = false;
    bool previousCamera = false;
    bool resetCamera = false;
    bool printCamera = false;
    bool screenshot = false;
    bool toggleOverlay = false;
    bool toggleRecording = false;
    bool quit = false;
};

// What the keys pressed since the last frame ask for; none while the overlay has the keyboard.
// Call between ImGui::NewFrame and the frame's end.
KeyActions keyActions(std::span<const KeyPress> presses);
// Orbit, pan, zoom, look and fly from this frame's mouse and keys; true when the camera moved.
bool applyCameraInput(CameraController& controller, float viewportHeight);

} // namespace hart
