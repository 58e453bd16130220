#include "scenegen/random_scene.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/primitive_extent.h"

namespace hart {
namespace {

using Rng = std::mt19937_64;   // its output sequence is fixed by the standard
using Layout = RandomSceneOptions::Layout;

constexpr float kSpacing = 5.0f;           // lattice step; uniform scenes have one object per kSpacing^3
constexpr float kClusterRegionGrowth = 2.0f;   // clustered scenes spread over a cube this much wider
constexpr float kClusterDensity = 2.0f;    // objects per volume inside a cluster, relative to uniform
constexpr std::size_t kObjectsPerCluster = 256;
constexpr float kGap = 0.01f;              // clearance kept between non-overlapping boxes
constexpr float kBoxInflation = 1.0001f;   // covers float rounding in worldAabb
constexpr float kGridMaxHalfExtent = 0.5f * (kSpacing - kGap);
constexpr int kTriesPerSize = 8;           // positions tried before an object shrinks
constexpr int kMaxShrinks = 12;
constexpr float kShrinkFactor = 0.75f;
constexpr float kStepsPerUnit = 1000.0f;   // generated numbers are multiples of 0.001: short files
constexpr float kQuantum = 1.0f / kStepsPerUnit;
constexpr float kCameraFovY = 60.0f;
constexpr float kSinHalfFov = 0.5f;        // sin(kCameraFovY / 2): a sphere of radius R fits at distance R / this
constexpr float kCameraMargin = 1.05f;
// The paper's mirrored image, which every scaling run so far and tests/pinned/tiled_counters.json
// were made with: unmirrored, the same wall would give counters a rounding away (a grazing ray).
// The forwards are unit length in float, so focal length 1 keeps their field of view exact.
constexpr bool kMirrored = true;
constexpr float kWallHalfDepth = 2.5f;         // wall scenes: z in +-this
constexpr float kWallObjectsPerArea = 0.22f;   // per unit of wall face: about a quarter of it covered

// std::uniform_real_distribution differs between standard libraries; this mapping does not.
float unitFloat(Rng& rng) { return static_cast<float>(rng() >> 40) * 0x1p-24f; }   // [0, 1), 24 bits
float uniform(Rng& rng, float lo, float hi) { return lo + (hi - lo) * unitFloat(rng); }
std::size_t uniformIndex(Rng& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }

// Divides exact integers in float, so the result is the float nearest a decimal and prints as one.
float quantize(float value) {
    return static_cast<float>(std::nearbyint(static_cast<double>(value) * kStepsPerUnit)) / kStepsPerUnit;
}

glm::vec3 quantize(glm::vec3 v) { return {quantize(v.x), quantize(v.y), quantize(v.z)}; }

float quantizedUniform(Rng& rng, float lo, float hi) { return quantize(uniform(rng, lo, hi)); }

// std::cbrt's last bit varies between libms; Newton's iteration on + * / does not.
double cubeRoot(double value) {
    double root = value > 1.0 ? value : 1.0;
    for (int i = 0; i < 100; ++i) root = (2.0 * root + value / (root * root)) / 3.0;
    return root;
}

std::size_t ceilCubeRoot(std::size_t n) {
    std::size_t k = 1;
    while (k * k * k < n) ++k;
    return k;
}

PrimitiveType sampleType(Rng& rng) {
    // Mandelbulbs cost tens of times more per evaluation: one for every eight of each other type.
    // The bevel box came after the seeded scenes (tests, pinned counters, the scaling walls): drawn,
    // it would change every one of them, so the draw leaves it out.
    constexpr std::size_t kCommonWeight = 8, kMandelbulbWeight = 1;
    const auto weight = [](PrimitiveType type) -> std::size_t {
        if (type == PrimitiveType::BevelBox) return 0;
        return type == PrimitiveType::Mandelbulb ? kMandelbulbWeight : kCommonWeight;
    };
    std::size_t total = 0;
    for (const PrimitiveInfo& info : allPrimitives()) total += weight(info.type);
    std::size_t pick = uniformIndex(rng, total);
    for (const PrimitiveInfo& info : allPrimitives()) {
        if (pick < weight(info.type)) return info.type;
        pick -= weight(info.type);
    }
    return PrimitiveType::Sphere;   // not reached: pick < total
}

// Parameters of a shape about one unit in size (bounding radius 0.4 to 2) inside primitive_table's ranges.
std::vector<float> sampleParams(Rng& rng, PrimitiveType type) {
    const auto u = [&](float lo, float hi) { return quantizedUniform(rng, lo, hi); };
    switch (type) {
    case PrimitiveType::Sphere: return {u(0.4f, 1.0f)};
    case PrimitiveType::Box: return {u(0.3f, 0.9f), u(0.3f, 0.9f), u(0.3f, 0.9f)};
    case PrimitiveType::RoundBox: {
        const float x = u(0.3f, 0.9f), y = u(0.3f, 0.9f), z = u(0.3f, 0.9f);
        return {x, y, z, quantize(std::min({x, y, z}) * uniform(rng, 0.0f, 0.5f))};
    }
    case PrimitiveType::BoxFrame: {
        const float x = u(0.4f, 0.9f), y = u(0.4f, 0.9f), z = u(0.4f, 0.9f);
        return {x, y, z, quantize(std::min({x, y, z}) * uniform(rng, 0.05f, 0.2f))};
    }
    case PrimitiveType::Torus: return {u(0.5f, 0.9f), u(0.1f, 0.35f)};
    case PrimitiveType::Link: return {u(0.1f, 0.6f), u(0.3f, 0.6f), u(0.08f, 0.2f)};
    case PrimitiveType::Capsule: return {u(0.3f, 1.2f), u(0.15f, 0.5f)};
    case PrimitiveType::CappedCylinder: return {u(0.3f, 0.9f), u(0.2f, 0.8f)};
    case PrimitiveType::Cone: return {u(15.0f, 45.0f), u(0.6f, 1.4f)};
    case PrimitiveType::Octahedron: return {u(0.5f, 1.1f)};
    case PrimitiveType::Pyramid: return {u(0.5f, 1.5f)};
    case PrimitiveType::HexPrism: return {u(0.3f, 0.8f), u(0.2f, 0.8f)};
    case PrimitiveType::Mandelbulb: return {};
    case PrimitiveType::BevelBox: {
        const float x = u(0.3f, 0.9f), y = u(0.3f, 0.9f), z = u(0.3f, 0.9f);
        const float side = std::min(x, z);
        return {x, y, z, quantize(std::min(side, y) * uniform(rng, 0.0f, 0.5f)), quantize(side * uniform(rng, 0.0f, 0.9f)),
                quantize(side * uniform(rng, 0.0f, 0.9f)), quantize(side * uniform(rng, 0.0f, 0.9f)), quantize(side * uniform(rng, 0.0f, 0.9f))};
    }
    case PrimitiveType::Csg: break;
    }
    throw std::invalid_argument("unknown primitive type " + std::to_string(static_cast<std::uint32_t>(type)));
}

SceneObject sampleShape(Rng& rng) {
    SceneObject object;
    object.type = sampleType(rng);
    object.params = sampleParams(rng, object.type);
    object.rotationDegrees = {quantizedUniform(rng, 0.0f, 360.0f), quantizedUniform(rng, 0.0f, 360.0f),
                              quantizedUniform(rng, 0.0f, 360.0f)};
    object.scale = quantizedUniform(rng, 0.6f, 1.4f);
    object.color = {quantizedUniform(rng, 0.1f, 1.0f), quantizedUniform(rng, 0.1f, 1.0f), quantizedUniform(rng, 0.1f, 1.0f)};
    return object;
}

// Half side of a cube about the object's origin that holds its worldAabb for every rotation:
// the rotated object-space box stays inside the sphere through that box's farthest corner.
// Independent of the rotation, so no sin or cos decides where objects go.
float rotationFreeHalfExtent(const SceneObject& object) {
    const Aabb local = primitiveObjectAabb(object.type, object.params);
    const glm::vec3 corner = glm::max(glm::abs(local.min), glm::abs(local.max));
    return object.scale * glm::length(corner) * kBoxInflation;
}

void shrink(SceneObject& object) { object.scale = std::max(kQuantum, quantize(object.scale * kShrinkFactor)); }

// Cubes already placed, bucketed by centre in a uniform grid of kSpacing cells. A query visits
// every cell where the centre of a cube touching it could lie (two or three per axis); positions
// outside the grid clamp to its border cells, which keeps that true.
class PlacedCubes {
public:
    // The region is +-regionHalfExtent per axis (a wall's z is much thinner than its x and y).
    PlacedCubes(glm::vec3 regionHalfExtent, std::size_t capacity)
        : origin_(-regionHalfExtent), cells_(glm::max(glm::ivec3(1), glm::ivec3(glm::ceil(2.0f * regionHalfExtent / kSpacing)))) {
        head_.assign(static_cast<std::size_t>(cells_.x) * static_cast<std::size_t>(cells_.y) * static_cast<std::size_t>(cells_.z), -1);
        next_.reserve(capacity);
        cubes_.reserve(capacity);
    }

    bool isFree(const glm::vec3& centre, float halfExtent) const {
        const float reach = halfExtent + largestHalfExtent_ + kGap;
        const glm::ivec3 first = cellOf(centre - reach), last = cellOf(centre + reach);
        for (int z = first.z; z <= last.z; ++z) {
            for (int y = first.y; y <= last.y; ++y) {
                for (int x = first.x; x <= last.x; ++x) {
                    for (std::int32_t i = head_[cellIndex({x, y, z})]; i >= 0; i = next_[static_cast<std::size_t>(i)]) {
                        const glm::vec4& other = cubes_[static_cast<std::size_t>(i)];
                        const glm::vec3 distance = glm::abs(glm::vec3(other) - centre);
                        const float clearance = halfExtent + other.w + kGap;
                        if (distance.x < clearance && distance.y < clearance && distance.z < clearance) return false;
                    }
                }
            }
        }
        return true;
    }

    void insert(const glm::vec3& centre, float halfExtent) {
        const std::size_t cell = cellIndex(cellOf(centre));
        next_.push_back(head_[cell]);
        head_[cell] = static_cast<std::int32_t>(cubes_.size());
        cubes_.emplace_back(centre, halfExtent);
        largestHalfExtent_ = std::max(largestHalfExtent_, halfExtent);
    }

private:
    glm::ivec3 cellOf(const glm::vec3& p) const {
        const glm::vec3 cell = glm::floor((p - origin_) / kSpacing);
        return glm::ivec3(glm::clamp(cell, glm::vec3(0.0f), glm::vec3(cells_ - 1)));
    }

    std::size_t cellIndex(const glm::ivec3& cell) const {
        const auto nx = static_cast<std::size_t>(cells_.x), ny = static_cast<std::size_t>(cells_.y);
        return (static_cast<std::size_t>(cell.z) * ny + static_cast<std::size_t>(cell.y)) * nx + static_cast<std::size_t>(cell.x);
    }

    glm::vec3 origin_;
    glm::ivec3 cells_;
    float largestHalfExtent_ = 0.0f;
    std::vector<std::int32_t> head_;   // per cell: last cube inserted there, or -1
    std::vector<std::int32_t> next_;   // per cube: the cube inserted before it in its cell
    std::vector<glm::vec4> cubes_;     // xyz centre, w half extent
};

glm::vec3 uniformInCube(Rng& rng, float halfExtent) {
    return {uniform(rng, -halfExtent, halfExtent), uniform(rng, -halfExtent, halfExtent), uniform(rng, -halfExtent, halfExtent)};
}

glm::vec3 uniformInBall(Rng& rng, float radius) {
    for (;;) {   // rejection: accepts with probability pi/6 per try
        const glm::vec3 p = uniformInCube(rng, 1.0f);
        if (glm::dot(p, p) <= 1.0f) return p * radius;
    }
}

// Where objects may go: a cube for uniform scenes, balls inside a larger cube for clustered ones
// (grid scenes need none).
struct Region {
    float halfExtent = 0.0f;               // every sampled position lies within +-halfExtent
    float halfDepth = 0.0f;                // wall scenes: z within +-halfDepth
    float clusterRadius = 0.0f;
    std::vector<glm::vec3> clusterCentres;
    std::size_t objectsPerCluster = 1;     // object i belongs to cluster i / objectsPerCluster
};

Region makeRegion(Rng& rng, const RandomSceneOptions& options) {
    const auto count = static_cast<double>(options.count);
    const float uniformSide = kSpacing * static_cast<float>(cubeRoot(count));
    Region region;
    if (options.layout == Layout::Uniform) {
        region.halfExtent = 0.5f * uniformSide;
    } else if (options.layout == Layout::Wall) {
        // count objects on a (2 halfExtent)^2 face at kWallObjectsPerArea.
        region.halfExtent = 0.5f * static_cast<float>(std::sqrt(count / kWallObjectsPerArea));
        region.halfDepth = kWallHalfDepth;
    } else {
        const std::size_t clusters = (options.count + kObjectsPerCluster - 1) / kObjectsPerCluster;
        const double perCluster = count / static_cast<double>(clusters);
        region.objectsPerCluster = (options.count + clusters - 1) / clusters;
        // (4/3) pi r^3 = perCluster * kSpacing^3 / kClusterDensity
        region.clusterRadius = kSpacing * static_cast<float>(cubeRoot(3.0 * perCluster / (4.0 * 3.14159265358979 * kClusterDensity)));
        const float side = kClusterRegionGrowth * uniformSide;
        const float centreHalfExtent = std::max(0.0f, 0.5f * side - region.clusterRadius);
        for (std::size_t i = 0; i < clusters; ++i) region.clusterCentres.push_back(quantize(uniformInCube(rng, centreHalfExtent)));
        region.halfExtent = centreHalfExtent + region.clusterRadius;
    }
    return region;
}

glm::vec3 gridPoint(std::size_t index, std::size_t count) {
    const std::size_t k = ceilCubeRoot(count);
    const glm::vec3 cell(static_cast<float>(index % k), static_cast<float>(index / k % k), static_cast<float>(index / (k * k)));
    return (cell - 0.5f * static_cast<float>(k - 1)) * kSpacing;
}

glm::vec3 samplePosition(Rng& rng, const Region& region, Layout layout, std::size_t index) {
    if (layout == Layout::Uniform) return quantize(uniformInCube(rng, region.halfExtent));
    if (layout == Layout::Wall) {
        const float x = uniform(rng, -region.halfExtent, region.halfExtent), y = uniform(rng, -region.halfExtent, region.halfExtent);
        return quantize(glm::vec3(x, y, uniform(rng, -region.halfDepth, region.halfDepth)));
    }
    // Consecutive objects share a cluster: placing them touches one part of memory at a time.
    const glm::vec3& centre = region.clusterCentres[index / region.objectsPerCluster];
    return quantize(centre + uniformInBall(rng, region.clusterRadius));
}

std::vector<SceneObject> placeOnGrid(Rng& rng, const RandomSceneOptions& options) {
    std::vector<SceneObject> objects;
    objects.reserve(options.count);
    for (std::size_t i = 0; i < options.count; ++i) {
        SceneObject object = sampleShape(rng);
        object.position = gridPoint(i, options.count);
        // Lattice points are kSpacing apart: cubes narrower than that cannot reach a neighbour's.
        while (options.nonOverlapping && rotationFreeHalfExtent(object) > kGridMaxHalfExtent) shrink(object);
        objects.push_back(std::move(object));
    }
    return objects;
}

std::vector<SceneObject> placeFreely(Rng& rng, const RandomSceneOptions& options, const Region& region) {
    std::vector<SceneObject> objects;
    objects.reserve(options.count);
    for (std::size_t i = 0; i < options.count; ++i) {
        SceneObject object = sampleShape(rng);
        object.position = samplePosition(rng, region, options.layout, i);
        objects.push_back(std::move(object));
    }
    return objects;
}

// Each object tries kTriesPerSize positions, then shrinks and tries again, up to kMaxShrinks times.
std::vector<SceneObject> placeApart(Rng& rng, const RandomSceneOptions& options, const Region& region) {
    std::vector<SceneObject> objects;
    objects.reserve(options.count);
    const float halfDepth = options.layout == Layout::Wall ? region.halfDepth : region.halfExtent;
    PlacedCubes placed(glm::vec3(region.halfExtent, region.halfExtent, halfDepth) + kSpacing, options.count);
    for (std::size_t i = 0; i < options.count; ++i) {
        SceneObject object = sampleShape(rng);
        bool isPlaced = false;
        for (int size = 0; !isPlaced; ++size) {
            if (size > kMaxShrinks) throw std::runtime_error("random scene: no free space for object " + std::to_string(i));
            if (size > 0) shrink(object);
            const float halfExtent = rotationFreeHalfExtent(object);
            for (int attempt = 0; attempt < kTriesPerSize && !isPlaced; ++attempt) {
                object.position = samplePosition(rng, region, options.layout, i);
                isPlaced = placed.isFree(object.position, halfExtent);
                if (isPlaced) placed.insert(object.position, halfExtent);
            }
        }
        objects.push_back(std::move(object));
    }
    return objects;
}

std::vector<SceneObject> placeObjects(Rng& rng, const RandomSceneOptions& options) {
    if (options.layout == Layout::Grid) return placeOnGrid(rng, options);
    const Region region = makeRegion(rng, options);
    return options.nonOverlapping ? placeApart(rng, options, region) : placeFreely(rng, options, region);
}

// A camera at the origin-centred sphere's radius / sin(fov/2) (plus margin) holds it all in view.
Camera framingCamera(const char* name, glm::vec3 towardsCamera, float boundingRadius) {
    const glm::vec3 direction = glm::normalize(towardsCamera);
    // Rounded up to centimetres: the radius comes through libm's tan for cones, the file should not.
    const float distance = std::ceil(boundingRadius * kCameraMargin / kSinHalfFov * 100.0f) / 100.0f;
    const glm::vec3 forward = glm::vec3(0.0f) - direction;   // not -direction, which writes -0
    return {.name = name, .position = direction * distance, .forward = forward, .up = {0, 1, 0}, .fovYDegrees = kCameraFovY,
            .mirrored = kMirrored};
}

} // namespace

std::string_view layoutName(Layout layout) {
    switch (layout) {
    case Layout::Grid: return "grid";
    case Layout::Uniform: return "uniform";
    case Layout::Clustered: return "clustered";
    case Layout::Wall: return "wall";
    }
    return "unknown";
}

std::optional<Layout> findLayout(std::string_view name) {
    for (Layout layout : {Layout::Grid, Layout::Uniform, Layout::Clustered, Layout::Wall}) {
        if (layoutName(layout) == name) return layout;
    }
    return std::nullopt;
}

Scene randomScene(const RandomSceneOptions& options) {
    if (options.count < 1 || options.count > kMaxSceneObjects) {
        throw std::invalid_argument("random scene: count must be between 1 and " + std::to_string(kMaxSceneObjects) +
                                    " (kMaxSceneObjects), got " + std::to_string(options.count));
    }
    Rng rng(options.seed);

    Scene scene;
    scene.name = "random_" + std::string(layoutName(options.layout)) + "_" + std::to_string(options.count) + "_s" +
                 std::to_string(options.seed) + (options.nonOverlapping ? "_nonoverlapping" : "");
    scene.objects = placeObjects(rng, options);

    float boundingRadius = 0.0f;   // about the origin, where every region is centred
    for (const SceneObject& object : scene.objects) {
        boundingRadius = std::max(boundingRadius, glm::length(object.position) + rotationFreeHalfExtent(object));
    }
    // A wall is seen face on, framed by its square face rather than its bounding sphere, so that
    // it fills the view: tan(30 degrees) = sqrt(3) / 3, no libm.
    float faceHalfExtent = 0.0f;
    for (const SceneObject& object : scene.objects) {
        const float reach = rotationFreeHalfExtent(object);
        faceHalfExtent = std::max({faceHalfExtent, std::abs(object.position.x) + reach, std::abs(object.position.y) + reach});
    }
    const float wallDistance = std::ceil((kWallHalfDepth + faceHalfExtent * kCameraMargin * std::sqrt(3.0f)) * 100.0f) / 100.0f;
    const Camera wallCamera{.name = "main", .position = {0.0f, 0.0f, wallDistance}, .forward = {0.0f, 0.0f, -1.0f}, .up = {0, 1, 0},
                            .fovYDegrees = kCameraFovY, .mirrored = kMirrored};
    scene.cameras = {options.layout == Layout::Wall ? wallCamera : framingCamera("main", {0.6f, 0.5f, 1.0f}, boundingRadius),
                     // Not straight down: the paper's camera basis takes world up (0, 1, 0).
                     framingCamera("top", {0.0f, 1.0f, 0.2f}, boundingRadius)};
    const float farthest = glm::length(scene.cameras[0].position) + boundingRadius;
    scene.march.maxDistance = std::max(scene.march.maxDistance, std::ceil(2.0f * farthest));
    return scene;
}

} // namespace hart
