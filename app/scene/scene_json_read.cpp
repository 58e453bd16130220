// Scene files: a validating reader that names the failing JSON path in every refusal.
#include "scene/scene_json.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "util/message_text.h"
#include "util/suggest.h"
#include "scene/csg.h"
#include "scene/json_document.h"
#include "scene/primitive_extent.h"
#include "util/text_file.h"

namespace hart {
namespace {

// Ordered: an error names the first offending field in file order, not in alphabetical order.
using Json = nlohmann::ordered_json; // what parseJsonDocument builds

constexpr std::uint32_t kMaxMarchSteps = 10'000'000;
// Doubles below this round to a finite float: FLT_MAX + half an ulp, where the tie rounds up.
constexpr double kFloatRoundsToInfinity = 0x1.ffffffp127;
constexpr double kFloatMax = std::numeric_limits<float>::max();
// How far an object reaches from its position, in bounding radii times scale (requireFiniteExtent).
constexpr double kExtentPerRadius = 2.0;
constexpr std::size_t kMaxEchoedChars = kMaxEchoedJsonChars; // user strings quoted back in errors
// Directions are normalized in float on the device; outside this, |v|^2 under- or overflows.
constexpr double kMinDirectionLength = 1e-18;
constexpr double kMaxDirectionLength = 1e18;
// sin of the smallest angle allowed between up and forward; below it the camera basis is noise.
constexpr double kMinUpForwardSine = 1e-4;

constexpr std::string_view kSceneFields[] = {"name", "image", "march", "background", "cameras", "objects"};
constexpr std::string_view kImageFields[] = {"width", "height"};
constexpr std::string_view kMarchFields[] = {"hit_epsilon", "max_distance", "max_steps", "bound_threshold", "relaxation"};
constexpr std::string_view kCameraFields[] = {"name", "position", "forward", "look_at", "up", "fov_y", "focal_length", "mirrored"};
constexpr std::string_view kObjectFields[] = {"type", "params", "position", "rotation", "scale", "color", "bound", "blend", "children"};

bool isFinite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Three significant digits: the size of a value that is refused for its size.
std::string magnitudeText(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 3).ptr;
    return {text, end};
}

// Shortest text that reads back as this float: bounds as written in primitive_table.cpp.
std::string floatText(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return {text, end};
}

// Nine significant digits, enough to tell apart the floats a double was computed from.
std::string approximateText(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 9).ptr;
    return {text, end};
}

bool isControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

std::string quotedForMessage(std::string_view userText) { return "\"" + truncated(userText, kMaxEchoedChars) + "\""; }

// What the file holds where something else was expected, for "got ..." in messages.
std::string describe(const Json& value) {
    switch (value.type()) {
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " value" : " values");
    case Json::value_t::string: return quotedForMessage(value.get_ref<const std::string&>());
    default: return value.dump(); // null, booleans and numbers print as written
    }
}

// Where a value sits in the document. Built on the stack as the reader descends; turned into
// text like "objects[3].params" only when an error names it.
struct JsonPath {
    const JsonPath* parent = nullptr;
    std::string_view key;  // field name, when not an element
    std::size_t index = 0; // array index, when an element
    bool isElement = false;

    JsonPath field(std::string_view name) const { return {this, name, 0, false}; }
    JsonPath element(std::size_t i) const { return {this, {}, i, true}; }

    std::string text() const {
        if (parent == nullptr) return {};
        std::string prefix = parent->text();
        if (isElement) return prefix + "[" + std::to_string(index) + "]";
        return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
    }
};

// Accepted interval of a number: lower < x (or <=) and x < upper (or <=).
struct NumberRange {
    float lower = -std::numeric_limits<float>::infinity();
    bool lowerInclusive = false;
    float upper = std::numeric_limits<float>::infinity();
    bool upperInclusive = false;

    bool contains(float x) const {
        return (lowerInclusive ? x >= lower : x > lower) && (upperInclusive ? x <= upper : x < upper);
    }
    // "> 0", ">= 0", "in (0, 180)", "in [0, 1]", or "" when any number will do.
    std::string text() const {
        if (std::isinf(lower) && std::isinf(upper)) return "";
        if (std::isinf(upper)) return (lowerInclusive ? ">= " : "> ") + floatText(lower);
        return std::string("in ") + (lowerInclusive ? "[" : "(") + floatText(lower) + ", " +
               floatText(upper) + (upperInclusive ? "]" : ")");
    }
};

constexpr NumberRange kAnyNumber{};
constexpr NumberRange kPositive{0.0f, false};
constexpr NumberRange kNonNegative{0.0f, true};
constexpr NumberRange kUnitInterval{0.0f, true, 1.0f, true};
constexpr NumberRange kFieldOfView{0.0f, false, 180.0f, false};
constexpr NumberRange kRelaxation{0.0f, true, 1.0f, false};
// The forward the device gets is the view direction at this length: the limits on a direction's.
constexpr NumberRange kFocalLength{static_cast<float>(kMinDirectionLength), true, static_cast<float>(kMaxDirectionLength), true};

// "1 number", "3 numbers".
std::string countOf(std::size_t count, std::string_view noun) {
    return std::to_string(count) + " " + std::string(noun) + (count == 1 ? "" : "s");
}

std::string joined(std::span<const std::string_view> names) {
    std::string out;
    for (std::string_view name : names) out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
}

// Every name "type" takes: the primitives, then the groups' operators.
std::vector<std::string> objectTypeNames() {
    std::vector<std::string> names;
    for (const PrimitiveInfo& info : allPrimitives()) names.emplace_back(info.name);
    for (const CsgOperatorInfo& info : allCsgOperators()) names.emplace_back(info.name);
    return names;
}

// " (link takes half_length, major_radius, minor_radius)", appended to params errors.
std::string paramsHint(const PrimitiveInfo& info) {
    std::string names;
    for (const ParamSpec& spec : info.params) names += (names.empty() ? "" : ", ") + std::string(spec.name);
    return " (" + std::string(info.name) + " takes " + (names.empty() ? "no parameters" : names) + ")";
}

// Reads one document into a Scene; every failure names the source and the JSON path. The objects
// are read as the parse completes each (StreamedArray), and a refusal among them is kept until
// the fields before them have been read, so that the refusal reported is the one a reader of the
// whole document would report: the JSON's validity first, then the fields in the order below.
class SceneReader : public StreamedArray {
public:
    explicit SceneReader(const std::string& sourceName) : StreamedArray("objects"), sourceName_(sourceName), source_(oneLine(sourceName)) {}

    Scene read(std::string_view jsonText, const std::string& defaultName) {
        const Json document = parseJsonDocument(jsonText, sourceName_, this);
        const JsonPath root;
        expectObject(document, root);
        rejectUnknownFields(document, root, kSceneFields);
        Scene scene;
        scene.name = defaultName;
        if (const Json* name = optionalField(document, "name")) scene.name = readName(*name, root.field("name"));
        if (const Json* image = optionalField(document, "image")) readImage(*image, root.field("image"), scene);
        if (const Json* march = optionalField(document, "march")) scene.march = readMarch(*march, root.field("march"));
        if (const Json* background = optionalField(document, "background")) {
            scene.background = readVec3(*background, root.field("background"), kUnitInterval);
        }
        scene.cameras = readCameras(requiredField(document, root, "cameras"), root.field("cameras"));
        scene.objects = readObjects(requiredField(document, root, "objects"), root.field("objects"));
        return scene;
    }

    void begin() override {
        objects_.clear();
        objectsSeen_ = 0;
        objectsRefusal_.reset();
        primitives_ = 0;
    }

    void element(Json&& value) override {
        if (++objectsSeen_ > kMaxSceneObjects || objectsRefusal_) return; // refused already
        const JsonPath root;
        try {
            objects_.push_back(readObject(value, root.field("objects").element(objectsSeen_ - 1), 0));
        } catch (const SceneError& refusal) {
            objectsRefusal_ = refusal;
            objects_ = {};
        }
    }

private:
    std::string sourceName_;
    std::string source_;
    mutable std::size_t primitives_ = 0; // read so far, at every depth of every group
    std::vector<SceneObject> objects_;   // the top-level objects, read as the parse reached each
    std::size_t objectsSeen_ = 0;        // elements of the objects array, read or not
    std::optional<SceneError> objectsRefusal_;

    [[noreturn]] void fail(const JsonPath& path, const std::string& problem) const {
        const std::string where = path.text();
        throw SceneError(oneLine(source_ + ": " + (where.empty() ? "top level" : where) + ": " + problem));
    }

    void expectObject(const Json& value, const JsonPath& path) const {
        if (!value.is_object()) fail(path, "expected an object, got " + describe(value));
    }

    // Any key outside the format is an error: a misspelt optional field would otherwise vanish.
    void rejectUnknownFields(const Json& object, const JsonPath& path, std::span<const std::string_view> known) const {
        for (const auto& [key, value] : object.items()) {
            if (std::find(known.begin(), known.end(), key) == known.end()) {
                const std::string shownKey = truncated(key, kMaxEchoedChars);
                const std::vector<std::string> names(known.begin(), known.end());
                fail(path.field(shownKey), "unknown field" + didYouMean(key, names) + " (expected one of: " + joined(known) + ")");
            }
        }
    }

    static const Json* optionalField(const Json& object, std::string_view name) {
        const auto it = object.find(name);
        return it == object.end() ? nullptr : &*it;
    }

    const Json& requiredField(const Json& object, const JsonPath& path, std::string_view name) const {
        const Json* value = optionalField(object, name);
        if (value == nullptr) fail(path.field(name), "missing required field");
        return *value;
    }

    std::string readName(const Json& value, const JsonPath& path) const {
        if (!value.is_string()) fail(path, "expected a string, got " + describe(value));
        const std::string& name = value.get_ref<const std::string&>();
        if (name.empty()) fail(path, "must not be empty");
        if (std::any_of(name.begin(), name.end(), isControl)) fail(path, "must not contain control characters");
        return name;
    }

    // subject names the value: "a number", or a parameter name such as "radius". Messages are
    // built only on failure; a large scene reads millions of numbers.
    float readFloat(const Json& value, const JsonPath& path, const NumberRange& range,
                    std::string_view subject = "a number") const {
        const auto refuse = [&](std::string_view qualifier, std::string_view note = "") {
            const std::string rangeText = range.text();
            fail(path, "expected " + std::string(subject) + (rangeText.empty() ? "" : " " + rangeText) +
                           std::string(qualifier) + ", got " + describe(value) + std::string(note));
        };
        if (!value.is_number()) refuse("");
        const double number = value.get<double>();
        // Also keeps the cast below defined: it is undefined for doubles that overflow float.
        if (!(std::abs(number) < kFloatRoundsToInfinity)) refuse(" within float range");
        const float result = static_cast<float>(number);
        // 1e-300 > 0 holds in the file; it is the float it becomes that is refused.
        if (!range.contains(result)) refuse("", result == 0.0f && number > 0.0 ? ", which is 0 in float" : "");
        return result;
    }

    // JSON's true or false only: 0, 1 and "true" are refused.
    bool readBool(const Json& value, const JsonPath& path) const {
        if (!value.is_boolean()) fail(path, "expected true or false, got " + describe(value));
        return value.get<bool>();
    }

    std::uint32_t readCount(const Json& value, const JsonPath& path, std::uint32_t lower, std::uint32_t upper) const {
        const auto refuse = [&] {
            fail(path, "expected an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "], got " + describe(value));
        };
        if (!value.is_number()) refuse();
        // Integral floats (600.0, 6e2) are accepted: JSON itself does not tell integers apart.
        const double number = value.get<double>();
        if (!(number >= lower && number <= upper) || std::trunc(number) != number) refuse();
        return static_cast<std::uint32_t>(number);
    }

    // Checks the array's length before touching its elements. paramsOf: the primitive whose
    // params these are, named in the message.
    void expectNumbers(const Json& value, const JsonPath& path, std::size_t count, const PrimitiveInfo* paramsOf = nullptr) const {
        const auto hint = [&] { return paramsOf != nullptr ? paramsHint(*paramsOf) : std::string(); };
        if (!value.is_array()) fail(path, "expected an array of " + countOf(count, "number") + ", got " + describe(value) + hint());
        if (value.size() != count) fail(path, "expected " + countOf(count, "number") + ", got " + std::to_string(value.size()) + hint());
    }

    glm::vec3 readVec3(const Json& value, const JsonPath& path, const NumberRange& range = kAnyNumber) const {
        expectNumbers(value, path, 3);
        glm::vec3 result;
        for (glm::length_t i = 0; i < 3; ++i) {
            const auto index = static_cast<std::size_t>(i);
            result[i] = readFloat(value[index], path.element(index), range);
        }
        return result;
    }

    void requireUsableDirection(const glm::vec3& direction, const JsonPath& path) const {
        if (direction == glm::vec3(0.0f)) fail(path, "must not be zero");
        const double length = glm::length(glm::dvec3(direction)); // no overflow: floats squared fit a double
        if (!(length >= kMinDirectionLength && length <= kMaxDirectionLength)) {
            fail(path, "expected a length in [" + approximateText(kMinDirectionLength) + ", " +
                           approximateText(kMaxDirectionLength) + "], got " + approximateText(length));
        }
    }

    void readImage(const Json& value, const JsonPath& path, Scene& scene) const {
        expectObject(value, path);
        rejectUnknownFields(value, path, kImageFields);
        if (const Json* width = optionalField(value, "width")) scene.width = readCount(*width, path.field("width"), 1, kMaxImageSide);
        if (const Json* height = optionalField(value, "height")) scene.height = readCount(*height, path.field("height"), 1, kMaxImageSide);
    }

    MarchSettings readMarch(const Json& value, const JsonPath& path) const {
        expectObject(value, path);
        rejectUnknownFields(value, path, kMarchFields);
        MarchSettings march;
        if (const Json* eps = optionalField(value, "hit_epsilon")) march.hitEpsilon = readFloat(*eps, path.field("hit_epsilon"), kPositive);
        if (const Json* dist = optionalField(value, "max_distance")) march.maxDistance = readFloat(*dist, path.field("max_distance"), kPositive);
        if (const Json* steps = optionalField(value, "max_steps")) march.maxSteps = readCount(*steps, path.field("max_steps"), 1, kMaxMarchSteps);
        if (const Json* threshold = optionalField(value, "bound_threshold")) {
            march.boundThreshold = readFloat(*threshold, path.field("bound_threshold"), kPositive);
        }
        if (const Json* relaxation = optionalField(value, "relaxation")) {
            march.relaxation = readFloat(*relaxation, path.field("relaxation"), kRelaxation);
        }
        return march;
    }

    std::vector<Camera> readCameras(const Json& value, const JsonPath& path) const {
        if (!value.is_array()) fail(path, "expected an array of cameras, got " + describe(value));
        if (value.empty()) fail(path, "expected at least one camera");
        std::vector<Camera> cameras;
        cameras.reserve(value.size());
        std::unordered_map<std::string, std::size_t> firstIndexOfName;
        for (std::size_t i = 0; i < value.size(); ++i) {
            const JsonPath cameraPath = path.element(i);
            cameras.push_back(readCamera(value[i], cameraPath));
            const auto [it, inserted] = firstIndexOfName.emplace(cameras.back().name, i);
            if (!inserted) {
                fail(cameraPath.field("name"), "duplicate camera name " + quotedForMessage(cameras.back().name) + " (also " +
                                                   path.element(it->second).text() + ")");
            }
        }
        return cameras;
    }

    Camera readCamera(const Json& value, const JsonPath& path) const {
        expectObject(value, path);
        rejectUnknownFields(value, path, kCameraFields);
        Camera camera;
        camera.name = readName(requiredField(value, path, "name"), path.field("name"));
        camera.position = readVec3(requiredField(value, path, "position"), path.field("position"));
        const Json* forward = optionalField(value, "forward");
        const Json* lookAt = optionalField(value, "look_at");
        if ((forward == nullptr) == (lookAt == nullptr)) {
            fail(path, std::string("expected exactly one of forward or look_at, got ") + (forward ? "both" : "neither"));
        }
        if (forward != nullptr) {
            camera.forward = readVec3(*forward, path.field("forward"));
            requireUsableDirection(camera.forward, path.field("forward"));
        } else {
            const JsonPath lookAtPath = path.field("look_at");
            camera.forward = readVec3(*lookAt, lookAtPath) - camera.position;
            if (camera.forward == glm::vec3(0.0f)) fail(lookAtPath, "must differ from position");
            requireUsableDirection(camera.forward, lookAtPath);
        }
        const Json* up = optionalField(value, "up");
        if (up != nullptr) {
            camera.up = readVec3(*up, path.field("up"));
            requireUsableDirection(camera.up, path.field("up"));
        }
        const glm::dvec3 f = glm::normalize(glm::dvec3(camera.forward));
        const glm::dvec3 u = glm::normalize(glm::dvec3(camera.up));
        if (glm::length(glm::cross(f, u)) < kMinUpForwardSine) {
            fail(path.field("up"), up != nullptr ? "must not be parallel to the view direction"
                                                 : "required here: the default [0, 1, 0] is parallel to the view direction");
        }
        camera.fovYDegrees = readFloat(requiredField(value, path, "fov_y"), path.field("fov_y"), kFieldOfView);
        if (const Json* focalLength = optionalField(value, "focal_length")) {
            camera.focalLength = readFloat(*focalLength, path.field("focal_length"), kFocalLength);
        }
        if (const Json* mirrored = optionalField(value, "mirrored")) camera.mirrored = readBool(*mirrored, path.field("mirrored"));
        return camera;
    }

    // An array here was streamed: the document holds it empty, its objects are in objects_.
    std::vector<SceneObject> readObjects(const Json& value, const JsonPath& path) {
        if (!value.is_array()) fail(path, "expected an array of objects, got " + describe(value));
        if (objectsSeen_ == 0) fail(path, "expected at least one object");
        // Past the limit, elements were counted and dropped: the count must not decide how much we hold.
        if (objectsSeen_ > kMaxSceneObjects) {
            fail(path, "expected at most " + std::to_string(kMaxSceneObjects) + " objects, got " + std::to_string(objectsSeen_));
        }
        if (objectsRefusal_) throw *objectsRefusal_;
        return std::move(objects_);
    }

    // depth: the groups around the object (0: a top-level object).
    SceneObject readObject(const Json& value, const JsonPath& path, std::size_t depth) const {
        expectObject(value, path);
        rejectUnknownFields(value, path, kObjectFields);
        SceneObject object;
        const JsonPath typePath = path.field("type");
        const Json& type = requiredField(value, path, "type");
        if (!type.is_string()) fail(typePath, "expected a primitive type or group name, got " + describe(type));
        const std::string& typeName = type.get_ref<const std::string&>();
        if (const std::optional<CsgOperator> op = findCsgOperator(typeName)) {
            readGroup(value, path, depth, *op, object);
        } else {
            const std::optional<PrimitiveType> found = findPrimitive(typeName);
            if (!found) {
                const std::vector<std::string> names = objectTypeNames();
                fail(typePath, "unknown primitive type " + describe(type) + didYouMean(typeName, names) + " (expected one of: " +
                                   wordList(names, ", ") + ")");
            }
            object.type = *found;
            for (const std::string_view groupField : {"blend", "children"}) {
                if (optionalField(value, groupField) != nullptr) {
                    fail(path.field(groupField), "only a group (union, intersection or subtraction) takes " + std::string(groupField));
                }
            }
            object.params = readParams(value, path, primitiveInfo(object.type));
            if (object.type == PrimitiveType::BevelBox) requireBevelsFit(object.params, path.field("params"));
            if (const Json* color = optionalField(value, "color")) object.color = readVec3(*color, path.field("color"), kUnitInterval);
            if (++primitives_ > kMaxSceneObjects) {
                fail(path, "the scene holds more than " + std::to_string(kMaxSceneObjects) + " primitives, groups' members included");
            }
        }
        if (const Json* position = optionalField(value, "position")) object.position = readVec3(*position, path.field("position"));
        if (const Json* rotation = optionalField(value, "rotation")) object.rotationDegrees = readVec3(*rotation, path.field("rotation"));
        if (const Json* scale = optionalField(value, "scale")) object.scale = readFloat(*scale, path.field("scale"), kPositive);
        if (const Json* bound = optionalField(value, "bound")) {
            if (depth > 0) fail(path.field("bound"), "only a top-level object takes a bound (a group's members are inside the group's)");
            object.bound = readBound(*bound, path.field("bound"));
        }
        requireFiniteExtent(object, path);
        if (object.isGroup() && depth == 0) requireEvaluatorFits(object, path);
        return object;
    }

    void readGroup(const Json& value, const JsonPath& path, std::size_t depth, CsgOperator op, SceneObject& group) const {
        group.type = PrimitiveType::Csg;
        group.csgOperator = op;
        if (depth >= kCsgMaxDepth) {
            fail(path, "groups nest deeper than " + std::to_string(kCsgMaxDepth) + " levels (kCsgMaxDepth), the most the reader takes");
        }
        if (optionalField(value, "params") != nullptr) fail(path.field("params"), "a group takes no params (its children are its shape)");
        if (optionalField(value, "color") != nullptr) fail(path.field("color"), "a group takes no color (it shows its children's, blended)");
        if (const Json* blend = optionalField(value, "blend")) group.blend = readFloat(*blend, path.field("blend"), kNonNegative, "a blend radius");
        const JsonPath childrenPath = path.field("children");
        const Json& children = requiredField(value, path, "children");
        if (!children.is_array()) fail(childrenPath, "expected an array of objects, got " + describe(children));
        const std::size_t least = op == CsgOperator::Subtraction ? 2 : 1;
        if (children.size() < least) {
            fail(childrenPath, "expected at least " + std::string(least == 1 ? "1 child" : "2 children") + " for " + std::string(csgOperatorName(op)) + ", got " +
                                   std::to_string(children.size()));
        }
        group.children.reserve(std::min(children.size(), kMaxSceneObjects));
        for (std::size_t i = 0; i < children.size(); ++i) group.children.push_back(readObject(children[i], childrenPath.element(i), depth + 1));
    }

    // A rounding wider than the box folds its distance over on itself: refused, as no box has it.
    void requireBevelsFit(const std::vector<float>& p, const JsonPath& path) const {
        const float smallest = std::min({p[0], p[1], p[2]});
        if (p[3] > smallest) fail(path.element(3), "edge_radius " + floatText(p[3]) + " exceeds the smallest half extent, " + floatText(smallest));
        const float side = std::min(p[0], p[2]);
        for (std::size_t i = 4; i < 8; ++i) {
            if (p[i] > side) {
                fail(path.element(i), std::string(primitiveInfo(PrimitiveType::BevelBox).params[i].name) + " " + floatText(p[i]) +
                                          " exceeds the smaller of half_x and half_z, " + floatText(side));
            }
        }
    }

    // The GPU evaluator runs a group's program with a stack of kCsgStackSize distances.
    void requireEvaluatorFits(const SceneObject& group, const JsonPath& path) const {
        const std::size_t need = csgStackNeed(group);
        if (need > gpu::kCsgStackSize) {
            fail(path, "the group needs " + std::to_string(need) + " distances on the evaluation stack, more than the GPU evaluator's " +
                           std::to_string(gpu::kCsgStackSize) + " (kCsgStackSize): give its later children fewer nested groups");
        }
    }

    // Bounds, BVHs and the renderer compute in float from the extent, scale and position: an
    // object whose size or place overflows float would load, then fail there naming no file.
    // Twice the bounding radius, times scale: a world box corner lies within sqrt(3) radii of
    // the position, and the numerical bound estimator starts at 2 radii.
    void requireFiniteExtent(const SceneObject& object, const JsonPath& path) const {
        const float radius = objectBoundingRadius(object);
        const Aabb box = objectLocalAabb(object);
        if (!std::isfinite(radius) || !isFinite(box.min) || !isFinite(box.max)) {
            if (object.isGroup()) fail(path, "the group's extent is not finite in float");
            fail(path.field("params"), "extent is not finite in float" + paramsHint(primitiveInfo(object.type)));
        }
        const double extent = kExtentPerRadius * double{radius} * double{object.scale};
        if (!(extent <= kFloatMax)) {
            fail(path, "extent " + magnitudeText(extent) + " (2 x bounding radius x scale) is not finite in float");
        }
        for (glm::length_t i = 0; i < 3; ++i) {
            const double reach = std::abs(double{object.position[i]}) + extent;
            if (!(reach <= kFloatMax)) {
                fail(path.field("position").element(static_cast<std::size_t>(i)),
                     "position plus extent " + magnitudeText(reach) + " is not finite in float");
            }
        }
    }

    BoundKind readBound(const Json& value, const JsonPath& path) const {
        if (value.is_string()) {
            if (const std::optional<BoundKind> bound = findOption<BoundKind>(value.get_ref<const std::string&>())) return *bound;
        }
        const std::string suggestion = value.is_string() ? didYouMean(value.get_ref<const std::string&>(), offeredNames<BoundKind>()) : "";
        fail(path, "expected one of " + wordList(offeredNames<BoundKind>(), ", ") + ", got " + describe(value) + suggestion);
    }

    std::vector<float> readParams(const Json& object, const JsonPath& objectPath, const PrimitiveInfo& info) const {
        const JsonPath path = objectPath.field("params");
        const Json* params = optionalField(object, "params");
        if (params == nullptr) {
            if (info.params.empty()) return {};
            fail(path, "missing required field" + paramsHint(info));
        }
        expectNumbers(*params, path, info.params.size(), &info);
        std::vector<float> result;
        result.reserve(info.params.size());
        for (std::size_t i = 0; i < info.params.size(); ++i) {
            const ParamSpec& spec = info.params[i];
            const NumberRange range{spec.lower, spec.lowerInclusive, spec.upper, false};
            result.push_back(readFloat((*params)[i], path.element(i), range, spec.name));
        }
        return result;
    }
};

} // namespace

Scene parseScene(std::string_view jsonText, const std::string& sourceName) {
    return SceneReader(sourceName).read(jsonText, std::filesystem::path(sourceName).stem().string());
}

Scene loadScene(const std::filesystem::path& path) {
    std::string text;
    try {
        text = readTextFile(path, kMaxSceneFileBytes, "limit for a scene file (kMaxSceneFileBytes)");
    } catch (const FileReadError& e) {
        throw SceneError(oneLine(e.what()));
    }
    return parseScene(text, path.string());
}

} // namespace hart
