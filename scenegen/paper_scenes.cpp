#include "scenegen/paper_scenes.h"

#include <array>
#include <deque>
#include <initializer_list>
#include <string>

#include "util/atomic_file.h"
#include "scene/scene_json.h"

namespace hart {
namespace {

// The paper's camera origins O_k = (3, 2, 8) + (2 - k) * 3 * F, written out.
constexpr std::array<glm::vec3, 4> kOrigins{{{0.9f, 0.8f, 2.0f}, {1.95f, 1.4f, 5.0f}, {3.0f, 2.0f, 8.0f}, {4.05f, 2.6f, 11.0f}}};
// The paper's F, not unit length: its length is the paper's focal length, so its 90 degrees
// show about 85.7.
constexpr glm::vec3 kForward{-0.35f, -0.2f, -1.0f};

constexpr glm::vec3 kRed{1, 0, 0}, kGreen{0, 1, 0}, kBlue{0, 0, 1};
constexpr glm::vec3 kYellow{1, 1, 0}, kMagenta{1, 0, 1}, kCyan{0, 1, 1};

// The paper's camera in hart's fields: focal length |F| as the float the renderer computes, so
// that its factor focal_length / |F| is exactly 1 and the device gets F bit for bit, and the
// paper's mirrored basis. The file writes the float in its shortest form, which reads back exactly.
Camera paperCamera(const char* name, std::size_t originIndex) {
    return {.name = name, .position = kOrigins.at(originIndex), .forward = kForward, .up = {0, 1, 0}, .fovYDegrees = 90.0f,
            .focalLength = glm::length(kForward), .mirrored = true};
}

SceneObject object(PrimitiveType type, std::initializer_list<float> params, glm::vec3 position, glm::vec3 color) {
    SceneObject o;
    o.type = type;
    o.params = params;
    o.position = position;
    o.color = color;
    return o;
}

// closeOrigin and normalOrigin index kOrigins: single objects use k0/k1, low and medium k1/k2, high k2/k3.
Scene paperScene(const char* name, std::size_t closeOrigin, std::size_t normalOrigin, std::vector<SceneObject> objects) {
    Scene scene;
    scene.name = name;
    scene.width = 600;
    scene.height = 600;
    scene.march = {.hitEpsilon = 0.001f, .maxDistance = 1000.0f, .maxSteps = 100000};
    scene.background = {1, 1, 1};
    scene.cameras = {paperCamera("close", closeOrigin), paperCamera("normal", normalOrigin)};
    scene.objects = std::move(objects);
    return scene;
}

SceneObject boxFrame(float halfExtent, float edge, glm::vec3 position) {
    return object(PrimitiveType::BoxFrame, {halfExtent, halfExtent, halfExtent, edge}, position, kBlue);
}

SceneObject hexPrism(float radiusAndHalfDepth, glm::vec3 position) {
    return object(PrimitiveType::HexPrism, {radiusAndHalfDepth, radiusAndHalfDepth}, position, kYellow);
}

SceneObject mandelbulb(glm::vec3 position, glm::vec3 color) { return object(PrimitiveType::Mandelbulb, {}, position, color); }

} // namespace

std::vector<Scene> paperScenes() {
    using T = PrimitiveType;
    const glm::vec3 origin{0, 0, 0};
    std::vector<Scene> scenes;
    scenes.push_back(paperScene("link", 0, 1, {object(T::Link, {0.8f, 0.8f, 0.2f}, origin, kRed)}));
    scenes.push_back(paperScene("octahedron", 0, 1, {object(T::Octahedron, {1.3f}, origin, kGreen)}));
    scenes.push_back(paperScene("box_frame", 0, 1, {object(T::BoxFrame, {0.9f, 0.9f, 1.0f, 0.1f}, origin, kBlue)}));
    scenes.push_back(paperScene("hex_prism", 0, 1, {hexPrism(0.8f, origin)}));
    scenes.push_back(paperScene("pyramid", 0, 1, {object(T::Pyramid, {4.0f}, {0, -1.5f, 0}, kMagenta)}));
    scenes.push_back(paperScene("mandelbulb", 0, 1, {mandelbulb(origin, kBlue)}));
    scenes.push_back(paperScene("low", 1, 2,
                                {object(T::Link, {0.8f, 0.8f, 0.2f}, {0, 0, 1.5f}, kRed),
                                 object(T::Link, {0.5f, 0.5f, 0.13f}, {-1.5f, 1.5f, 0}, kRed),
                                 object(T::Octahedron, {1.0f}, {1.5f, 1.5f, 1.5f}, kGreen),
                                 object(T::Octahedron, {1.1f}, {-1.5f, -1.5f, 1.5f}, kGreen)}));
    scenes.push_back(paperScene("medium", 1, 2,
                                {boxFrame(0.7f, 0.05f, {0, 1, 0}),
                                 boxFrame(0.6f, 0.04f, {-2, -1, 2}),
                                 boxFrame(0.8f, 0.06f, {2, -1, -2}),
                                 boxFrame(0.5f, 0.03f, {-2, 2, -2}),
                                 hexPrism(0.6f, {2, -1, 2}),
                                 hexPrism(0.8f, {-2, 0, -1}),
                                 hexPrism(0.5f, {2, 1, -2}),
                                 object(T::Pyramid, {2.0f}, {0, -2, 0}, kMagenta),
                                 object(T::Pyramid, {1.8f}, {2, 1, 1}, kMagenta),
                                 object(T::Pyramid, {2.2f}, {-2, -2, -2}, kMagenta)}));
    scenes.push_back(paperScene("high", 2, 3,
                                {mandelbulb({0, 4, 0}, kCyan), mandelbulb({2, -2, 2}, kCyan),
                                 mandelbulb({0, -4, -2}, kYellow), mandelbulb({0, 0, 4}, kYellow),
                                 mandelbulb({4, 0, 0}, kMagenta), mandelbulb({-4, 4, 2}, kMagenta),
                                 mandelbulb({4, 4, -4}, kRed), mandelbulb({-4, 0, -2}, kRed),
                                 mandelbulb({-4, -4, 0}, kGreen), mandelbulb({-2, 0, -4}, kGreen),
                                 mandelbulb({2, -4, -4}, kBlue), mandelbulb({-2, -2, 4}, kBlue)}));
    return scenes;
}

std::vector<std::filesystem::path> writePaperScenes(const std::filesystem::path& outDir) {
    // Every file is written whole beside its target before any target changes (a target that is a
    // folder is refused there); a deque, since PendingFile does not move.
    std::vector<std::filesystem::path> targets;
    std::deque<PendingFile> pending;
    for (const Scene& scene : paperScenes()) {
        targets.push_back(outDir / (scene.name + ".json"));
        pending.emplace_back(targets.back(), sceneToJson(scene));
    }
    for (PendingFile& file : pending) file.commit();
    return targets;
}

const Scene* findPaperScene(const std::vector<Scene>& scenes, std::string_view name) {
    for (const Scene& scene : scenes) {
        if (scene.name == name) return &scene;
    }
    return nullptr;
}

} // namespace hart
