// The overlay's panel: what the scene and the frame cost, the controls, the keys. It edits the
// settings in place; the caller sees what changed by comparing them with the last frame's.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <vulkan/vulkan.hpp>

#include "accel/csg_pruning.h"
#include "demo/demo_settings.h"
#include "gpu/gpu_context.h"
#include "render/scene_setup.h"

namespace hart {

// The last GPU frame times, for the scrolling graph.
class FrameTimeHistory {
public:
    void push(float ms);
    const float* data() const { return times.data(); }
    int size() const { return static_cast<int>(count); }                  // samples so far, at most 240
    int offset() const { return count < times.size() ? 0 : static_cast<int>(next); } // the oldest one
    float latest() const;
    float largest() const;

private:
    std::array<float, 240> times{};
    std::size_t next = 0;
    std::size_t count = 0;
};

struct PanelFacts {
    std::string scenePath;
    const PreparedScene* scene = nullptr;
    const CsgPruningStats* csgGrid = nullptr; // the CSG groups' pruning grids as uploaded (no cells: none)
    double csgGridMs = 0.0;                   // building them, on the host
    std::string csgGridNotice;                // Renderer::csgGridNotice: the grids came down from the cells asked for
    const DeviceInfo* device = nullptr; // its name is shown; what it can run decides "auto"
    vk::Extent2D window;
    vk::Extent2D trace;
    const FrameTimeHistory* gpuTimes = nullptr;
    float framesPerSecond = 0.0f;
    std::string camera;            // the named camera, or "free" once moved
    std::vector<std::string> cameraNames;
    bool rebuilding = false;       // a reload or new settings are being prepared
    double lastPrepareMs = 0.0;
    std::string sceneError;        // why the file on disk is not shown; empty when it is
    std::string status;            // e.g. where the last screenshot went
    std::string cameraLine;        // the camera as a scene-file line, once printed (V)
};

struct PanelRequests {
    int camera = -1;               // index of a named camera to go to
    bool screenshot = false;
    bool printCamera = false;      // as the V key
    bool motion = false;           // the motion slider was let go: prepare the scene for settings.motion
};

PanelRequests drawPanel(const PanelFacts& facts, DemoSettings& settings);

} // namespace hart
