#include "demo/overlay_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "demo/demo_input.h"

namespace hart {
namespace {

// A combo over the values an option's table offers (options/option_values.h); true when the
// choice changed.
template <class T>
bool combo(const char* label, T& value) {
    bool changed = false;
    if (ImGui::BeginCombo(label, optionName(value))) {
        for (const T v : offeredValues<T>()) {
            if (ImGui::Selectable(optionName(v), v == value) && v != value) {
                value = v;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

void sceneSection(const PanelFacts& facts) {
    const PreparedScene& prepared = *facts.scene;
    ImGui::Text("%s", facts.scenePath.c_str());
    ImGui::Text("%zu objects, bounds in %.1f ms", prepared.scene.objects.size(), prepared.boundsMs);
    if (prepared.bvh) {
        ImGui::Text("BVH %zu nodes, %u leaves, depth %u", prepared.bvh->nodes.size(), prepared.bvh->leafCount, prepared.bvh->depth);
        ImGui::Text("BVH built in %.1f ms", prepared.bvh->buildMs);
    } else if (prepared.bvhLeftOut) {
        ImGui::Text("BVH: none (%zu objects fit one leaf; pick a BVH to build one)", prepared.scene.objects.size());
    } else {
        ImGui::Text("BVH: none (brute force)");
    }
    if (facts.csgGrid && facts.csgGrid->cells > 0) {
        ImGui::Text("CSG pruning grids of %u cells (%u split), %.1f M words, built in %.0f ms", facts.csgGrid->targetCells,
                    facts.csgGrid->splitCells, facts.csgGrid->words / 1e6, facts.csgGridMs);
    }
    if (!facts.csgGridNotice.empty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s", facts.csgGridNotice.c_str());
    if (prepared.scene.motion.moves()) {
        ImGui::Text("moving: CSG leaves up to %.3g, every %.3g s (bounds and grids built for that reach)", prepared.scene.motion.amplitude,
                    prepared.scene.motion.periodSeconds);
    }
    if (facts.rebuilding) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "preparing the scene...");
    else if (facts.lastPrepareMs > 0.0) ImGui::Text("last reload or rebuild: %.0f ms", facts.lastPrepareMs);
    if (!facts.sceneError.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s (showing the last good scene)", facts.sceneError.c_str());
        ImGui::PopStyleColor();
    }
}

void frameSection(const PanelFacts& facts) {
    ImGui::Text("%s", facts.device->name.c_str());
    ImGui::Text("window %ux%u, trace %ux%u, %.1f fps", facts.window.width, facts.window.height, facts.trace.width,
                facts.trace.height, static_cast<double>(facts.framesPerSecond));
    const FrameTimeHistory& times = *facts.gpuTimes;
    char caption[64];
    std::snprintf(caption, sizeof caption, "GPU %.2f ms", static_cast<double>(times.latest()));
    ImGui::PlotLines("##gpu", times.data(), times.size(), times.offset(), caption, 0.0f, std::max(times.largest(), 1.0f) * 1.1f,
                     ImVec2(0.0f, 60.0f));
}

void controlsSection(const PanelFacts& facts, DemoSettings& s, PanelRequests& requests) {
    AccelerationOptions& a = s.acceleration;
    const PreparedScene& prepared = *facts.scene;

    if (ImGui::BeginCombo("camera", facts.camera.c_str())) {
        for (std::size_t i = 0; i < facts.cameraNames.size(); ++i) {
            if (ImGui::Selectable(facts.cameraNames[i].c_str(), facts.cameraNames[i] == facts.camera)) requests.camera = static_cast<int>(i);
        }
        ImGui::EndCombo();
    }
    if (ImGui::Button("print camera (V)")) requests.printCamera = true;
    if (!facts.cameraLine.empty()) ImGui::TextWrapped("%s", facts.cameraLine.c_str());
    combo("shading", s.shading);

    // "scene" keeps each object's own bound from the file.
    const char* boundLabel = a.bounds ? optionName(*a.bounds) : "scene";
    if (ImGui::BeginCombo("bounds", boundLabel)) {
        if (ImGui::Selectable("scene", !a.bounds)) a.bounds.reset();
        for (BoundKind kind : offeredValues<BoundKind>()) {
            if (ImGui::Selectable(optionName(kind), a.bounds == kind)) a.bounds = kind;
        }
        ImGui::EndCombo();
    }
    combo("bound estimator", a.estimator);
    if (combo("BVH", a.bvh)) a.bvhByPreset = false; // picked here: built even for a scene of one leaf
    // Without a BVH only ray culling differs from brute force; brute force is "BVH none", no traversal.
    combo("traversal", a.traversal);
    // "auto" picks by traversal and object count every frame, as hart render's --path auto,
    // and says what it picked.
    const std::string autoLabel =
        std::string("auto (") + optionName(chooseTracePath(*facts.device, a.traversal, prepared.scene.objects.size())) + ")";
    if (ImGui::BeginCombo("path", s.path ? optionName(*s.path) : autoLabel.c_str())) {
        if (ImGui::Selectable("auto", !s.path)) s.path.reset();
        for (TracePath path : offeredValues<TracePath>()) {
            if (ImGui::Selectable(optionName(path), s.path == path)) s.path = path;
        }
        ImGui::EndCombo();
    }

    ImGui::SliderFloat("resolution scale", &s.resolutionScale, kMinResolutionScale, kMaxResolutionScale, "%.2f",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
    float epsilon = s.hitEpsilon.value_or(prepared.scene.march.hitEpsilon);
    if (ImGui::SliderFloat("hit epsilon", &epsilon, 1e-6f, 0.1f, "%.6f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
        s.hitEpsilon = epsilon;
    }
    int steps = static_cast<int>(std::min<std::uint32_t>(s.maxSteps.value_or(prepared.scene.march.maxSteps), 1'000'000));
    if (ImGui::SliderInt("max steps", &steps, 1, 1'000'000, "%d", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
        s.maxSteps = static_cast<std::uint32_t>(steps);
    }
    // Only where something can move; the scene is prepared again when the slider is let go, not
    // at every value it passes, since bounds and pruning grids are built for the amplitude.
    if (prepared.scene.hasGroups()) {
        ImGui::SliderFloat("motion", &s.motion, 0.0f, kMaxDemoMotion, "%.4f", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
        if (ImGui::IsItemDeactivatedAfterEdit()) requests.motion = true;
    }
    if (ImGui::Button("screenshot (P)")) requests.screenshot = true;
    if (!facts.status.empty()) {
        ImGui::SameLine();
        ImGui::TextUnformatted(facts.status.c_str());
    }
}

void keysSection() {
    if (ImGui::BeginTable("keys", 2)) {
        for (const KeyBinding& b : keyBindings()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(b.keys);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(b.action);
        }
        ImGui::EndTable();
    }
}

} // namespace

void FrameTimeHistory::push(float ms) {
    times[next] = ms;
    next = (next + 1) % times.size();
    count = std::min(count + 1, times.size());
}

float FrameTimeHistory::latest() const { return count ? times[(next + times.size() - 1) % times.size()] : 0.0f; }

float FrameTimeHistory::largest() const {
    return *std::max_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(count == 0 ? 1 : count));
}

PanelRequests drawPanel(const PanelFacts& facts, DemoSettings& settings) {
    PanelRequests requests;
    ImGui::SetNextWindowPos(ImVec2(6.0f, 6.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(330.0f, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.75f);
    // Collapsed at first in a small window, so that the trace stays visible (H hides it all).
    ImGui::SetNextWindowCollapsed(ImGui::GetIO().DisplaySize.y < 500.0f, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("hart-demo (H hides)")) {
        ImGui::PushItemWidth(-120.0f); // room for the labels
        if (ImGui::CollapsingHeader("scene", ImGuiTreeNodeFlags_DefaultOpen)) sceneSection(facts);
        if (ImGui::CollapsingHeader("frame", ImGuiTreeNodeFlags_DefaultOpen)) frameSection(facts);
        if (ImGui::CollapsingHeader("controls", ImGuiTreeNodeFlags_DefaultOpen)) controlsSection(facts, settings, requests);
        if (ImGui::CollapsingHeader("keys")) keysSection();
        ImGui::PopItemWidth();
    }
    ImGui::End();
    return requests;
}

} // namespace hart
