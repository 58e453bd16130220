// Scene files: the writer, whose output parseScene reads back as exactly the scene written.
#include "scene/scene_json.h"

#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "scene/csg.h"
#include "util/atomic_file.h"

namespace hart {
namespace {

// Text is appended directly rather than through a json DOM: scenes reach millions of objects.

// Appends the shortest text that the reader (decimal -> double -> float) turns back into value.
// That double rounding can miss: an exhaustive search over all floats found +-7.038531e-26
// (0x1.5c87fap-84), whose shortest form reads back as a neighbour. Those are written as the
// float's exact double value, which always reads back.
void appendNumber(std::string& out, float value) {
    if (!std::isfinite(value)) {
        out += "null"; // JSON has no NaN or infinity; the reader then names the field
        return;
    }
    if (value == 0.0f && std::signbit(value)) {
        out += "-0.0"; // "-0" would read back as the integer 0 and lose the sign
        return;
    }
    char text[32];
    auto end = std::to_chars(text, text + sizeof text, value).ptr;
    double readBack = 0.0;
    std::from_chars(text, end, readBack);
    if (static_cast<float>(readBack) != value) end = std::to_chars(text, text + sizeof text, double{value}).ptr;
    out.append(text, end);
}

void appendVec3(std::string& out, const glm::vec3& v) {
    out += '[';
    appendNumber(out, v.x);
    out += ", ";
    appendNumber(out, v.y);
    out += ", ";
    appendNumber(out, v.z);
    out += ']';
}

void appendString(std::string& out, const std::string& text) {
    out += nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void appendCamera(std::string& out, const Camera& camera) {
    out += "{\"name\": ";
    appendString(out, camera.name);
    out += ", \"position\": ";
    appendVec3(out, camera.position);
    out += ", \"forward\": ";
    appendVec3(out, camera.forward);
    out += ", \"up\": ";
    appendVec3(out, camera.up);
    out += ", \"fov_y\": ";
    appendNumber(out, camera.fovYDegrees);
    out += ", \"focal_length\": ";
    appendNumber(out, camera.focalLength);
    out += camera.mirrored ? ", \"mirrored\": true}" : ", \"mirrored\": false}";
}

void appendTransform(std::string& out, const SceneObject& object) {
    out += ", \"position\": ";
    appendVec3(out, object.position);
    out += ", \"rotation\": ";
    appendVec3(out, object.rotationDegrees);
    out += ", \"scale\": ";
    appendNumber(out, object.scale);
}

// depth: the groups around the object. A primitive takes one line; a group opens a line, then
// its children one a line, indented by depth (the bound is a top-level field only).
void appendObject(std::string& out, const SceneObject& object, std::size_t depth) {
    out += "{\"type\": \"";
    out += object.isGroup() ? csgOperatorName(object.csgOperator) : primitiveInfo(object.type).name; // identifiers: nothing to escape
    out += '"';
    if (object.isGroup()) {
        out += ", \"blend\": ";
        appendNumber(out, object.blend);
    } else {
        out += ", \"params\": [";
        for (std::size_t i = 0; i < object.params.size(); ++i) {
            if (i > 0) out += ", ";
            appendNumber(out, object.params[i]);
        }
        out += ']';
    }
    appendTransform(out, object);
    if (!object.isGroup()) {
        out += ", \"color\": ";
        appendVec3(out, object.color);
    }
    if (depth == 0) {
        out += ", \"bound\": \"";
        out += optionName(object.bound); // identifiers: nothing to escape
        out += '"';
    }
    if (object.isGroup()) {
        const std::string indent(4 + 2 * (depth + 1), ' ');
        out += ", \"children\": [";
        for (std::size_t i = 0; i < object.children.size(); ++i) {
            out += i == 0 ? "\n" : ",\n";
            out += indent;
            appendObject(out, object.children[i], depth + 1);
        }
        out += "\n" + std::string(4 + 2 * depth, ' ') + "]";
    }
    out += '}';
}

} // namespace

// One camera and one object per line (a group: a line per member): readable, and diffs of
// generated scenes stay small.
std::string sceneToJson(const Scene& scene) {
    std::string out = "{\n  \"name\": ";
    appendString(out, scene.name);
    out += ",\n  \"image\": {\"width\": " + std::to_string(scene.width) + ", \"height\": " + std::to_string(scene.height) + "}";
    out += ",\n  \"march\": {\"hit_epsilon\": ";
    appendNumber(out, scene.march.hitEpsilon);
    out += ", \"max_distance\": ";
    appendNumber(out, scene.march.maxDistance);
    out += ", \"max_steps\": " + std::to_string(scene.march.maxSteps);
    out += ", \"bound_threshold\": ";
    appendNumber(out, scene.march.boundThreshold);
    out += ", \"relaxation\": ";
    appendNumber(out, scene.march.relaxation);
    out += '}';
    out += ",\n  \"background\": ";
    appendVec3(out, scene.background);
    out += ",\n  \"cameras\": [";
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        out += i == 0 ? "\n    " : ",\n    ";
        appendCamera(out, scene.cameras[i]);
    }
    out += "\n  ],\n  \"objects\": [";
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        out += i == 0 ? "\n    " : ",\n    ";
        appendObject(out, scene.objects[i], 0);
    }
    out += "\n  ]\n}\n";
    return out;
}

std::string cameraToJson(const Camera& camera) {
    std::string out;
    appendCamera(out, camera);
    return out;
}

void saveScene(const Scene& scene, const std::filesystem::path& path) { writeFileAtomically(path, sceneToJson(scene)); }

} // namespace hart
