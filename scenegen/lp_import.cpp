#include "scenegen/lp_import.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/json_document.h"
#include "scene/object_transform.h"
#include "scene/scene_json.h"
#include "util/message_text.h"

namespace hart {
namespace {

using Json = nlohmann::ordered_json;

// LipschitzPruning's trees nest deeply (its molecule is a chain 1 001 deep); deeper than this is
// refused before the reader's recursion could run out of stack.
constexpr std::size_t kMaxTreeDepth = 4096;
// How far a matrix may be from a rotation times a uniform scale (relative, per entry).
constexpr double kRigidTolerance = 1e-4;

constexpr std::string_view kOperatorFields[] = {"nodeType", "matrix", "blendMode", "blendRadius", "leftChild", "rightChild"};
constexpr std::string_view kRootFields[] = {"aabb_min", "aabb_max"};
constexpr std::string_view kPrimitiveCommonFields[] = {"nodeType", "matrix", "primitiveType", "color", "round_x", "round_y"};

// A 3x4 affine map from the world to a node's frame: p -> linear p + offset (double, composed
// as the loader composes its floats; rounded to float once, at the end).
struct Affine {
    glm::dmat3 linear{1.0};
    glm::dvec3 offset{0.0};
};

// The loader's composition: parent * node, the node's own matrix applied to a point first.
Affine compose(const Affine& parent, const Affine& node) {
    return {parent.linear * node.linear, parent.linear * node.offset + parent.offset};
}

class LpReader {
public:
    explicit LpReader(const std::string& source) : source_(oneLine(source)) {}

    Scene read(const Json& document) {
        expectObject(document);
        Scene scene;
        scene.name = std::filesystem::path(source_).stem().string();
        if (scene.name.empty()) scene.name = "imported";
        scene.width = kLipschitzPruningWidth;
        scene.height = kLipschitzPruningHeight;
        scene.march.hitEpsilon = 5e-4f;  // its near-field stop, |d| < min(5e-4, 5e-4 t)
        scene.march.maxDistance = 100.0f;
        scene.background = glm::vec3(1.0f);
        Camera camera;
        camera.name = "default";
        camera.position = {0.0f, 0.0f, 3.0f};
        camera.forward = {0.0f, 0.0f, -3.0f}; // look_at the origin
        camera.fovYDegrees = 90.0f;
        scene.cameras.push_back(camera);
        for (const std::string_view field : kRootFields) readVec3(requiredField(document, field), field);
        SceneObject root = readNode(document, Affine{}, 0, true);
        if (!root.isGroup()) { // a lone primitive: a group of one keeps its colour and transform as they are
            SceneObject group;
            group.type = PrimitiveType::Csg;
            group.children.push_back(std::move(root));
            root = std::move(group);
        }
        root.bound = BoundKind::Box;
        scene.objects.push_back(std::move(root));
        return scene;
    }

private:
    std::string source_;
    std::vector<std::string> path_; // the JSON path of the node being read, a segment per level

    [[noreturn]] void fail(std::string_view field, const std::string& problem) const {
        std::string where;
        for (const std::string& segment : path_) where += (where.empty() || segment.front() == '[' ? "" : ".") + segment;
        if (!field.empty()) where += (where.empty() ? "" : ".") + std::string(field);
        throw SceneError(oneLine(source_ + ": " + (where.empty() ? "top level" : where) + ": " + problem));
    }

    void expectObject(const Json& value) const {
        if (!value.is_object()) fail("", "expected an object, got " + std::string(value.type_name()));
    }

    const Json& requiredField(const Json& node, std::string_view name) const {
        const auto it = node.find(name);
        if (it == node.end()) fail(name, "missing required field");
        return *it;
    }

    // Fields outside these lists (the root's aabb too, where root) are refused: a field the
    // importer does not read would otherwise be dropped without a word.
    void rejectUnknownFields(const Json& node, std::initializer_list<std::span<const std::string_view>> known, bool root,
                             std::string_view what) const {
        for (const auto& [key, value] : node.items()) {
            bool found = root && std::find(std::begin(kRootFields), std::end(kRootFields), key) != std::end(kRootFields);
            for (const std::span<const std::string_view> list : known) found = found || std::find(list.begin(), list.end(), key) != list.end();
            if (!found) fail(truncated(key, kMaxEchoedJsonChars), "a field " + std::string(what) + " does not take in LipschitzPruning's format");
        }
    }

    double readNumber(const Json& value, std::string_view field) const {
        if (!value.is_number()) fail(field, "expected a number, got " + std::string(value.type_name()));
        const double number = value.get<double>();
        if (!std::isfinite(number) || std::abs(number) > 1e30) fail(field, "expected a finite number, got " + value.dump());
        return number;
    }

    std::vector<double> readNumbers(const Json& value, std::string_view field, std::size_t count) const {
        if (!value.is_array() || value.size() != count) fail(field, "expected an array of " + std::to_string(count) + " numbers");
        std::vector<double> out;
        for (const Json& element : value) out.push_back(readNumber(element, field));
        return out;
    }

    glm::dvec3 readVec3(const Json& value, std::string_view field) const {
        const std::vector<double> v = readNumbers(value, field, 3);
        return {v[0], v[1], v[2]};
    }

    // "matrix": 12 numbers, three rows of a 3x4 matrix (the loader rounds them to float).
    Affine readMatrix(const Json& node) const {
        const std::vector<double> m = readNumbers(requiredField(node, "matrix"), "matrix", 12);
        Affine a;
        for (int row = 0; row < 3; ++row) {
            for (int column = 0; column < 3; ++column) {
                a.linear[column][row] = static_cast<float>(m[static_cast<std::size_t>(4 * row + column)]);
            }
            a.offset[row] = static_cast<float>(m[static_cast<std::size_t>(4 * row + 3)]);
        }
        return a;
    }

    std::string readString(const Json& node, std::string_view field) const {
        const Json& value = requiredField(node, field);
        if (!value.is_string()) fail(field, "expected a string, got " + std::string(value.type_name()));
        return value.get<std::string>();
    }

    SceneObject readNode(const Json& node, const Affine& parent, std::size_t depth, bool root) {
        expectObject(node);
        if (depth >= kMaxTreeDepth) fail("", "the tree nests deeper than " + std::to_string(kMaxTreeDepth) + " nodes");
        const std::string type = readString(node, "nodeType");
        const Affine frame = compose(parent, readMatrix(node));
        if (type == "binaryOperator") return readOperator(node, frame, depth, root);
        if (type == "primitive") return readPrimitive(node, frame, root);
        fail("nodeType", "expected binaryOperator or primitive, got " + quoted(type));
    }

    static std::string quoted(std::string_view text) { return "\"" + truncated(text, kMaxEchoedJsonChars) + "\""; }

    SceneObject readOperator(const Json& node, const Affine& frame, std::size_t depth, bool root) {
        rejectUnknownFields(node, {kOperatorFields}, root, "an operator");
        const std::string mode = readString(node, "blendMode");
        SceneObject group;
        group.type = PrimitiveType::Csg;
        if (mode == "union") group.csgOperator = CsgOperator::Union;
        else if (mode == "sub") group.csgOperator = CsgOperator::Subtraction;
        else if (mode == "inter") group.csgOperator = CsgOperator::Intersection;
        else fail("blendMode", "expected union, sub or inter, got " + quoted(mode));
        // The loader keeps k in a float whose three low bits carry the operator.
        const auto k = static_cast<float>(readNumber(requiredField(node, "blendRadius"), "blendRadius"));
        group.blend = std::bit_cast<float>(std::bit_cast<std::uint32_t>(k) & ~7u);
        if (!(group.blend >= 0.0f)) fail("blendRadius", "expected a blend radius >= 0, got " + requiredField(node, "blendRadius").dump());
        SceneObject left = readChild(node, "leftChild", frame, depth);
        SceneObject right = readChild(node, "rightChild", frame, depth);
        // A child of the same operator and blend radius is folded in: ((a op b) op c) is the group
        // (a, b, c); union and intersection are symmetric, so c op (a op b) is (a, b, c) too.
        const bool symmetric = group.csgOperator != CsgOperator::Subtraction;
        if (sameGroup(left, group)) {
            group.children = std::move(left.children);
            group.children.push_back(std::move(right));
        } else if (symmetric && sameGroup(right, group)) {
            group.children = std::move(right.children);
            group.children.push_back(std::move(left));
        } else {
            group.children.push_back(std::move(left));
            group.children.push_back(std::move(right));
        }
        return group;
    }

    static bool sameGroup(const SceneObject& child, const SceneObject& group) {
        return child.isGroup() && child.csgOperator == group.csgOperator &&
               std::bit_cast<std::uint32_t>(child.blend) == std::bit_cast<std::uint32_t>(group.blend);
    }

    SceneObject readChild(const Json& node, std::string_view field, const Affine& frame, std::size_t depth) {
        const Json& child = requiredField(node, field);
        path_.emplace_back(field);
        SceneObject object = readNode(child, frame, depth + 1, false);
        path_.pop_back();
        return object;
    }

    SceneObject readPrimitive(const Json& node, Affine toPrimitive, bool root) const {
        const std::string type = readString(node, "primitiveType");
        SceneObject leaf;
        const auto extra = [&](std::initializer_list<std::string_view> fields) {
            rejectUnknownFields(node, {kPrimitiveCommonFields, std::span(fields.begin(), fields.size())}, root, "a " + type);
        };
        const auto number = [&](std::string_view field) { return static_cast<float>(readNumber(requiredField(node, field), field)); };
        if (type == "sphere") {
            extra({"radius"});
            leaf.type = PrimitiveType::Sphere;
            leaf.params = {number("radius")};
        } else if (type == "cylinder") {
            extra({"height", "radius"});
            leaf.type = PrimitiveType::CappedCylinder;
            leaf.params = {0.5f * number("height"), number("radius")};
        } else if (type == "cone") {
            // Its cone: base of radius r at y = -h/2, apex at y = h/2; hart's apex is its origin.
            extra({"height", "radius"});
            const float height = number("height"), radius = number("radius");
            leaf.type = PrimitiveType::Cone;
            leaf.params = {static_cast<float>(glm::degrees(std::atan2(double{radius}, double{height}))), height};
            toPrimitive.offset.y -= 0.5 * height;
        } else if (type == "box") {
            extra({"sides", "bevel"});
            leaf.type = PrimitiveType::BevelBox;
            leaf.params = boxParams(node);
        } else {
            fail("primitiveType", "expected sphere, box, cylinder or cone, got " + quoted(type));
        }
        const std::vector<double> color = readNumbers(requiredField(node, "color"), "color", 3);
        for (int i = 0; i < 3; ++i) {
            // The loader packs each channel in 8 bits: min(uint(c * 255.99), 255) / 255.
            const float channel = std::clamp(static_cast<float>(color[static_cast<std::size_t>(i)]), 0.0f, 1.0f);
            leaf.color[i] = static_cast<float>(std::min(static_cast<std::uint32_t>(channel * 255.99f), 255u)) / 255.0f;
        }
        setRigidTransform(leaf, toPrimitive);
        return leaf;
    }

    // sides: full side lengths; bevel: the four corner radii of the xz section as the loader
    // quantizes them (its shader decodes half of each, in steps of max(side x, side z) / 510);
    // round_x, round_y: the top and bottom cap roundings, which hart's bevel box has as one.
    std::vector<float> boxParams(const Json& node) const {
        const std::vector<double> sides = readNumbers(requiredField(node, "sides"), "sides", 3);
        const std::vector<double> bevel = readNumbers(requiredField(node, "bevel"), "bevel", 4);
        const auto roundTop = static_cast<float>(readNumber(requiredField(node, "round_x"), "round_x"));
        const auto roundBottom = static_cast<float>(readNumber(requiredField(node, "round_y"), "round_y"));
        if (roundTop != roundBottom) {
            fail("round_y", "differs from round_x: hart's bevel_box rounds its top and bottom caps alike");
        }
        const float sx = static_cast<float>(sides[0]), sy = static_cast<float>(sides[1]), sz = static_cast<float>(sides[2]);
        const float encodeScale = std::max(sx, sz) * 2.0f;
        const float decodeScale = std::max(0.5f * sx, 0.5f * sz) * 2.0f;
        std::vector<float> params{0.5f * sx, 0.5f * sy, 0.5f * sz, roundTop};
        for (std::size_t i = 0; i < 4; ++i) {
            const float corner = static_cast<float>(bevel[i]);
            const float code = corner * 255.0f * 2.0f / encodeScale;
            if (!(code >= 0.0f && code < 256.0f)) {
                fail("bevel", "corner " + std::to_string(i) + " does not fit the loader's 8 bits (expected 0 to max(side x, side z))");
            }
            params.push_back(std::floor(code) * decodeScale / 255.0f / 2.0f);
        }
        return params;
    }

    // world -> primitive: p_prim = A p + b with A = R^T / s for a rotation R and scale s.
    void setRigidTransform(SceneObject& leaf, const Affine& toPrimitive) const {
        const glm::dmat3& a = toPrimitive.linear;
        const double det = glm::determinant(a);
        if (!(det > 0.0)) fail("matrix", "the composed matrix mirrors or collapses space (determinant " + std::to_string(det) + ")");
        const double inverseScale = std::cbrt(det);
        const glm::dmat3 rotationT = a / inverseScale;
        const glm::dmat3 shouldBeIdentity = rotationT * glm::transpose(rotationT);
        for (int c = 0; c < 3; ++c) {
            for (int r = 0; r < 3; ++r) {
                if (std::abs(shouldBeIdentity[c][r] - (c == r ? 1.0 : 0.0)) > kRigidTolerance) {
                    fail("matrix", "the composed matrix is not a rotation times a uniform scale (hart objects take no shear)");
                }
            }
        }
        const glm::dmat3 rotation = glm::transpose(rotationT);
        const double scale = 1.0 / inverseScale;
        leaf.scale = static_cast<float>(scale);
        leaf.position = glm::vec3(-scale * (rotation * toPrimitive.offset)) + 0.0f; // + 0: no -0 in the file
        leaf.rotationDegrees = eulerDegrees(rotation);
    }

    // R = Rz Ry Rx (scene/object_transform.h) back to its angles.
    static glm::vec3 eulerDegrees(const glm::dmat3& r) {
        // glm: r[column][row]. R[2][0] (row 2, column 0) = -sin(y).
        const double sinY = std::clamp(-r[0][2], -1.0, 1.0);
        const double y = std::asin(sinY);
        double x = 0.0, z = 0.0;
        if (std::abs(sinY) < 0.9999999) {
            x = std::atan2(r[1][2], r[2][2]);
            z = std::atan2(r[0][1], r[0][0]);
        } else { // gimbal lock: z folds into x
            x = std::atan2(-r[2][1], r[1][1]);
        }
        return glm::vec3(glm::degrees(glm::dvec3(x, y, z))) + 0.0f;
    }
};

} // namespace

Scene importLipschitzPruning(std::string_view jsonText, const std::string& sourceName) {
    const Json document = parseJsonDocument(jsonText, sourceName);
    const Scene scene = LpReader(sourceName).read(document);
    // Checked as the scene file it becomes: every limit of the reader and the evaluator.
    Scene checked = parseScene(sceneToJson(scene), sourceName + " (imported)");
    checked.name = scene.name;
    return checked;
}

} // namespace hart
