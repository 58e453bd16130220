// The scene model: what a scene file describes, independent of JSON and of the GPU.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "options/option_values.h"
#include "scene/primitive_table.h"

namespace hart {

// Largest object count a scene may claim; beyond it loading is refused before allocating.
inline constexpr std::size_t kMaxSceneObjects = 2'000'000;
// Largest scene file read: hart-scenegen writes ~200 bytes per object, so kMaxSceneObjects fit
// in ~400 MiB; a file claiming far more objects is refused by its size, before it is read.
inline constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t{1} << 30;
// Largest image side a scene or flag may ask for (lavapipe's maxImageDimension2D; the device's own
// limit is checked again when the target is created).
inline constexpr std::uint32_t kMaxImageSide = 16384;

// The early out around an object (the paper's section 6.2): outside the bound by at least the
// threshold, the bound's distance stands in for the object's.

// How a CSG group combines its children (scene-file "type": union, intersection, subtraction).
enum class CsgOperator : std::uint32_t {
    Union = gpu::kCsgUnion,
    Intersection = gpu::kCsgIntersection,
    Subtraction = gpu::kCsgSubtraction, // the first child minus each of the others
};

// A primitive, or a CSG group (type Csg) of children in its own frame (scene/csg.h).
struct SceneObject {
    PrimitiveType type = PrimitiveType::Sphere;
    BoundKind bound = BoundKind::None;      // scene-file field "bound": none, sphere or box (top level only)
    std::vector<float> params;              // as in the file; count and ranges per primitive_table
    glm::vec3 position{0.0f};
    glm::vec3 rotationDegrees{0.0f};        // Euler angles, applied X, then Y, then Z (R = Rz*Ry*Rx)
    float scale = 1.0f;                     // uniform
    glm::vec3 color{1.0f};                  // a group's colour comes from its children's
    // A group's operator, blend radius k (its frame's units; 0: hard) and children, folded left:
    // ((c0 op c1) op c2) ...
    CsgOperator csgOperator = CsgOperator::Union;
    float blend = 0.0f;
    std::vector<SceneObject> children{};

    bool isGroup() const { return type == PrimitiveType::Csg; }
};

// A pinhole camera. fov_y is the true vertical field of view unless focalLength says otherwise;
// the paper's camera (forward's length as a focal length, a mirrored basis) is focalLength =
// |F| and mirrored = true, which hart-scenegen paper writes (docs/scene-format.md, Cameras).
struct Camera {
    std::string name;
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};   // the view direction; its length means nothing (kept as given, so files round-trip)
    glm::vec3 up{0.0f, 1.0f, 0.0f};         // world up used to build the basis
    float fovYDegrees = 90.0f;              // the image plane at focalLength has half-height tan(fovY / 2)
    float focalLength = 1.0f;               // 1: fovYDegrees is the field of view; the paper's is |F|
    bool mirrored = false;                  // the paper's basis right = cross(up, F): +x on the image's left
};

struct MarchSettings {
    float hitEpsilon = 0.001f;
    float maxDistance = 1000.0f;
    std::uint32_t maxSteps = 100000;
    float boundThreshold = 0.001f;          // the paper's early-out threshold, world units
    float relaxation = 0.0f;                // over-relaxation w in [0, 1): steps of (1 + w) d (Keinert et al. 2014)
};

// A built-in motion of the primitives inside CSG groups, for scenes that change every frame: each
// leaf swings along its own direction, sin(2 pi t / period + its phase) times amplitude (world
// units), so none ever lies farther than amplitude from where the file puts it (scene/leaf_motion.h).
// Everything hart bounds or prunes is built once for that reach; a frame rewrites the leaves alone.
struct SceneMotion {
    float amplitude = 0.0f;                 // 0: the scene stands still
    float periodSeconds = 2.0f;

    bool moves() const { return amplitude > 0.0f; }
};

struct Scene {
    std::string name;                       // file stem by default
    std::uint32_t width = 600;
    std::uint32_t height = 600;
    MarchSettings march;
    glm::vec3 background{1.0f};
    std::vector<Camera> cameras;            // at least one
    std::vector<SceneObject> objects;       // at least one
    SceneMotion motion;                     // set by --motion, not by the file
    // Cells of each group's pruning grid: set by --csg-cells, not by the file; 0: the default,
    // kCsgGridCellsDefault, or fewer where the device cannot bind the grids (render/scene_buffers.h).
    std::uint32_t csgGridCells = 0;
    std::uint32_t csgGridCellsOrDefault() const { return csgGridCells ? csgGridCells : kCsgGridCellsDefault; }

    const Camera* findCamera(const std::string& cameraName) const;
    // The index of the camera a --camera flag names (0, the first, for ""); a name this scene
    // (read from sceneFile) lacks is a UsageError that suggests the closest and lists them all.
    std::size_t cameraIndex(const std::string& cameraName, const std::string& sceneFile) const;
    bool hasGroups() const; // a CSG group among the objects: something to prune, something --motion moves
};

} // namespace hart
