// Scene files: what the reader accepts and refuses (with which message), and the writer's round trip.
#include "scene/scene_json.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hart {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

const fs::path kScenesDir = fs::path(HART_TEST_DATA_DIR) / "scenes";

// The smallest valid scene; error cases edit one thing in it.
Json minimalScene() {
    return Json::parse(R"({
        "cameras": [{"name": "main", "position": [0, 0, 3], "forward": [0, 0, -1], "fov_y": 60}],
        "objects": [{"type": "sphere", "params": [1]}]
    })");
}

// The SceneError message parseScene gives for text, or a failure if it accepts it.
std::string errorForText(const std::string& text, const std::string& sourceName = "t.json") {
    try {
        parseScene(text, sourceName);
    } catch (const SceneError& error) {
        return error.what();
    }
    ADD_FAILURE() << "accepted: " << text;
    return {};
}

std::string errorFor(const Json& document) { return errorForText(document.dump()); }

Scene parsed(const Json& document) { return parseScene(document.dump(), "t.json"); }

void expectSameBits(float actual, float expected, const std::string& what) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(actual), std::bit_cast<std::uint32_t>(expected))
        << what << ": " << actual << " vs " << expected;
}

void expectSameBits(const glm::vec3& actual, const glm::vec3& expected, const std::string& what) {
    for (glm::length_t i = 0; i < 3; ++i) expectSameBits(actual[i], expected[i], what + "[" + std::to_string(i) + "]");
}

void expectSameScene(const Scene& actual, const Scene& expected) {
    EXPECT_EQ(actual.name, expected.name);
    EXPECT_EQ(actual.width, expected.width);
    EXPECT_EQ(actual.height, expected.height);
    expectSameBits(actual.march.hitEpsilon, expected.march.hitEpsilon, "hitEpsilon");
    expectSameBits(actual.march.maxDistance, expected.march.maxDistance, "maxDistance");
    EXPECT_EQ(actual.march.maxSteps, expected.march.maxSteps);
    expectSameBits(actual.march.boundThreshold, expected.march.boundThreshold, "boundThreshold");
    expectSameBits(actual.background, expected.background, "background");
    ASSERT_EQ(actual.cameras.size(), expected.cameras.size());
    for (std::size_t i = 0; i < expected.cameras.size(); ++i) {
        const std::string at = "cameras[" + std::to_string(i) + "].";
        EXPECT_EQ(actual.cameras[i].name, expected.cameras[i].name);
        expectSameBits(actual.cameras[i].position, expected.cameras[i].position, at + "position");
        expectSameBits(actual.cameras[i].forward, expected.cameras[i].forward, at + "forward");
        expectSameBits(actual.cameras[i].up, expected.cameras[i].up, at + "up");
        expectSameBits(actual.cameras[i].fovYDegrees, expected.cameras[i].fovYDegrees, at + "fov_y");
        expectSameBits(actual.cameras[i].focalLength, expected.cameras[i].focalLength, at + "focal_length");
        EXPECT_EQ(actual.cameras[i].mirrored, expected.cameras[i].mirrored) << at << "mirrored";
    }
    ASSERT_EQ(actual.objects.size(), expected.objects.size());
    for (std::size_t i = 0; i < expected.objects.size(); ++i) {
        const std::string at = "objects[" + std::to_string(i) + "].";
        const SceneObject& a = actual.objects[i];
        const SceneObject& e = expected.objects[i];
        EXPECT_EQ(a.type, e.type) << at << "type";
        ASSERT_EQ(a.params.size(), e.params.size()) << at << "params";
        for (std::size_t p = 0; p < e.params.size(); ++p) expectSameBits(a.params[p], e.params[p], at + "params");
        expectSameBits(a.position, e.position, at + "position");
        expectSameBits(a.rotationDegrees, e.rotationDegrees, at + "rotation");
        expectSameBits(a.scale, e.scale, at + "scale");
        expectSameBits(a.color, e.color, at + "color");
        EXPECT_EQ(a.bound, e.bound) << at << "bound";
    }
}

// ---- refusals, one edit of the minimal scene each ----

struct ErrorCase {
    std::string name;
    std::function<void(Json&)> edit;
    std::string expected; // the message after "t.json: "
};

std::ostream& operator<<(std::ostream& out, const ErrorCase& c) { return out << c.name; }

const std::string kObjectFieldList = "(expected one of: type, params, position, rotation, scale, color, bound, blend, children)";

const ErrorCase kErrorCases[] = {
    // unknown fields, at every level
    {"UnknownTopLevelField", [](Json& s) { s["objetcs"] = s["objects"]; },
     "objetcs: unknown field (did you mean objects?) (expected one of: name, image, march, background, cameras, objects)"},
    {"UnknownObjectField", [](Json& s) { s["objects"][0]["colour"] = {1, 0, 0}; }, "objects[0].colour: unknown field (did you mean color?) " + kObjectFieldList},
    {"UnknownCameraField", [](Json& s) { s["cameras"][0]["fov"] = 60; },
     "cameras[0].fov: unknown field (did you mean fov_y?) (expected one of: name, position, forward, look_at, up, fov_y, focal_length, mirrored)"},
    {"HandednessIsNotAField", [](Json& s) { s["cameras"][0]["handedness"] = "left"; },
     "cameras[0].handedness: unknown field (expected one of: name, position, forward, look_at, up, fov_y, focal_length, mirrored)"},
    {"UnknownImageField", [](Json& s) { s["image"] = {{"w", 1}}; }, "image.w: unknown field (expected one of: width, height)"},
    {"UnknownMarchField", [](Json& s) { s["march"] = {{"epsilon", 1}}; },
     "march.epsilon: unknown field (expected one of: hit_epsilon, max_distance, max_steps, bound_threshold, relaxation)"},
    {"UnknownFieldBeforeMissingOne", [](Json& s) { s["objects"][0] = {{"tpye", "sphere"}, {"params", {1}}}; },
     "objects[0].tpye: unknown field (did you mean type?) " + kObjectFieldList},
    {"UnknownFieldNameIsSanitized", [](Json& s) { s["objects"][0]["a\nb"] = 1; }, "objects[0].a\\x0Ab: unknown field " + kObjectFieldList},
    {"UnknownFieldNameKeepsUtf8", [](Json& s) { s["objects"][0]["colo\u00e9r"] = 1; },
     "objects[0].colo\u00e9r: unknown field " + kObjectFieldList},
    {"UnknownFieldNameEscapesC1Controls", [](Json& s) { s["objects"][0]["a\u0085b"] = 1; },
     "objects[0].a\\xC2\\x85b: unknown field " + kObjectFieldList},
    {"UnknownFieldNameIsTruncated", [](Json& s) { s["objects"][0][std::string(100, 'k')] = 1; },
     "objects[0]." + std::string(40, 'k') + "...: unknown field " + kObjectFieldList},
    // missing required fields
    {"MissingCameras", [](Json& s) { s.erase("cameras"); }, "cameras: missing required field"},
    {"MissingObjects", [](Json& s) { s.erase("objects"); }, "objects: missing required field"},
    {"MissingType", [](Json& s) { s["objects"][0].erase("type"); }, "objects[0].type: missing required field"},
    {"MissingParams", [](Json& s) { s["objects"][0].erase("params"); }, "objects[0].params: missing required field (sphere takes radius)"},
    {"MissingCameraName", [](Json& s) { s["cameras"][0].erase("name"); }, "cameras[0].name: missing required field"},
    {"MissingCameraPosition", [](Json& s) { s["cameras"][0].erase("position"); }, "cameras[0].position: missing required field"},
    {"MissingFov", [](Json& s) { s["cameras"][0].erase("fov_y"); }, "cameras[0].fov_y: missing required field"},
    // wrong types
    {"ImageNotObject", [](Json& s) { s["image"] = {600, 600}; }, "image: expected an object, got an array of 2 values"},
    {"MarchNotObject", [](Json& s) { s["march"] = nullptr; }, "march: expected an object, got null"},
    {"CamerasNotArray", [](Json& s) { s["cameras"] = s["cameras"][0]; }, "cameras: expected an array of cameras, got an object"},
    {"CameraNotObject", [](Json& s) { s["cameras"][0] = "main"; }, "cameras[0]: expected an object, got \"main\""},
    {"ObjectsNotArray", [](Json& s) { s["objects"] = "sphere"; }, "objects: expected an array of objects, got \"sphere\""},
    {"ObjectNotObject", [](Json& s) { s["objects"][0] = true; }, "objects[0]: expected an object, got true"},
    {"TypeNotString", [](Json& s) { s["objects"][0]["type"] = 0; }, "objects[0].type: expected a primitive type or group name, got 0"},
    {"ParamsNotArray", [](Json& s) { s["objects"][0]["params"] = 1; },
     "objects[0].params: expected an array of 1 number, got 1 (sphere takes radius)"},
    {"ParamNotNumber", [](Json& s) { s["objects"][0]["params"] = {"1"}; }, "objects[0].params[0]: expected radius > 0, got \"1\""},
    {"PositionNotArray", [](Json& s) { s["objects"][0]["position"] = {{"x", 0}}; },
     "objects[0].position: expected an array of 3 numbers, got an object"},
    {"PositionElementNull", [](Json& s) { s["objects"][0]["position"] = {0, nullptr, 0}; },
     "objects[0].position[1]: expected a number, got null"},
    {"SceneNameNotString", [](Json& s) { s["name"] = 5; }, "name: expected a string, got 5"},
    {"CameraNameNotString", [](Json& s) { s["cameras"][0]["name"] = {1}; }, "cameras[0].name: expected a string, got an array of 1 value"},
    {"WidthString", [](Json& s) { s["image"] = {{"width", "600"}}; }, "image.width: expected an integer in [1, 16384], got \"600\""},
    {"ScaleBoolean", [](Json& s) { s["objects"][0]["scale"] = false; }, "objects[0].scale: expected a number > 0, got false"},
    // names
    {"EmptySceneName", [](Json& s) { s["name"] = ""; }, "name: must not be empty"},
    {"EmptyCameraName", [](Json& s) { s["cameras"][0]["name"] = ""; }, "cameras[0].name: must not be empty"},
    {"CameraNameWithNewline", [](Json& s) { s["cameras"][0]["name"] = "a\nb"; }, "cameras[0].name: must not contain control characters"},
    // wrong array counts
    {"ParamCountShort", [](Json& s) { s["objects"][0] = {{"type", "link"}, {"params", {0.8, 0.8}}}; },
     "objects[0].params: expected 3 numbers, got 2 (link takes half_length, major_radius, minor_radius)"},
    {"ParamCountLong", [](Json& s) { s["objects"][0]["params"] = {1, 2}; }, "objects[0].params: expected 1 number, got 2 (sphere takes radius)"},
    {"ParamsForMandelbulb", [](Json& s) { s["objects"][0] = {{"type", "mandelbulb"}, {"params", {8}}}; },
     "objects[0].params: expected 0 numbers, got 1 (mandelbulb takes no parameters)"},
    {"ColorTwoNumbers", [](Json& s) { s["objects"][0]["color"] = {1, 0}; }, "objects[0].color: expected 3 numbers, got 2"},
    {"UpFourNumbers", [](Json& s) { s["cameras"][0]["up"] = {0, 1, 0, 0}; }, "cameras[0].up: expected 3 numbers, got 4"},
    // numbers that do not fit a float
    {"PositionOverflowsFloat", [](Json& s) { s["objects"][0]["position"] = {1e39, 0, 0}; },
     "objects[0].position[0]: expected a number within float range, got 1e+39"},
    {"RotationJustAboveFloatMax", [](Json& s) { s["objects"][0]["rotation"] = {0, 0, -3.5e38}; },
     "objects[0].rotation[2]: expected a number within float range, got -3.5e+38"},
    {"RadiusOverflowsFloat", [](Json& s) { s["objects"][0]["params"] = {1e300}; },
     "objects[0].params[0]: expected radius > 0 within float range, got 1e+300"},
    {"RadiusUnderflowsToZero", [](Json& s) { s["objects"][0]["params"] = {1e-50}; }, "objects[0].params[0]: expected radius > 0, got 1e-50, which is 0 in float"},
    // out of range
    {"UnknownType", [](Json& s) { s["objects"][0]["type"] = "blob"; },
     "objects[0].type: unknown primitive type \"blob\" (expected one of: sphere, box, round_box, box_frame, torus, link, "
     "capsule, capped_cylinder, cone, octahedron, pyramid, hex_prism, mandelbulb, bevel_box, union, intersection, subtraction)"},
    {"ZeroRadius", [](Json& s) { s["objects"][0]["params"] = {0}; }, "objects[0].params[0]: expected radius > 0, got 0"},
    {"NegativeHalfLength", [](Json& s) { s["objects"][0] = {{"type", "link"}, {"params", {-0.001, 0.5, 0.1}}}; },
     "objects[0].params[0]: expected half_length >= 0, got -0.001"},
    {"ConeAngle90", [](Json& s) { s["objects"][0] = {{"type", "cone"}, {"params", {90, 1}}}; },
     "objects[0].params[0]: expected half_angle_degrees in (0, 90), got 90"},
    {"BoxThirdHalfExtentNegative", [](Json& s) { s["objects"][0] = {{"type", "box"}, {"params", {1, 1, -1}}}; },
     "objects[0].params[2]: expected half_z > 0, got -1"},
    {"ZeroScale", [](Json& s) { s["objects"][0]["scale"] = 0; }, "objects[0].scale: expected a number > 0, got 0"},
    {"NegativeScale", [](Json& s) { s["objects"][0]["scale"] = -2.5; }, "objects[0].scale: expected a number > 0, got -2.5"},
    {"ColorAboveOne", [](Json& s) { s["objects"][0]["color"] = {1, 1.5, 0}; }, "objects[0].color[1]: expected a number in [0, 1], got 1.5"},
    {"BackgroundBelowZero", [](Json& s) { s["background"] = {0, 0, -0.5}; }, "background[2]: expected a number in [0, 1], got -0.5"},
    {"HitEpsilonZero", [](Json& s) { s["march"] = {{"hit_epsilon", 0}}; }, "march.hit_epsilon: expected a number > 0, got 0"},
    {"MaxDistanceNegative", [](Json& s) { s["march"] = {{"max_distance", -1}}; }, "march.max_distance: expected a number > 0, got -1"},
    {"MaxStepsZero", [](Json& s) { s["march"] = {{"max_steps", 0}}; }, "march.max_steps: expected an integer in [1, 10000000], got 0"},
    {"MaxStepsTooMany", [](Json& s) { s["march"] = {{"max_steps", 10000001}}; },
     "march.max_steps: expected an integer in [1, 10000000], got 10000001"},
    {"BoundThresholdZero", [](Json& s) { s["march"] = {{"bound_threshold", 0}}; },
     "march.bound_threshold: expected a number > 0, got 0"},
    {"BoundThresholdNegative", [](Json& s) { s["march"] = {{"bound_threshold", -0.001}}; },
     "march.bound_threshold: expected a number > 0, got -0.001"},
    {"BoundThresholdString", [](Json& s) { s["march"] = {{"bound_threshold", "0.01"}}; },
     "march.bound_threshold: expected a number > 0, got \"0.01\""},
    {"RelaxationOne", [](Json& s) { s["march"] = {{"relaxation", 1.0}}; },
     "march.relaxation: expected a number in [0, 1), got 1.0"},
    {"RelaxationNegative", [](Json& s) { s["march"] = {{"relaxation", -0.1}}; },
     "march.relaxation: expected a number in [0, 1), got -0.1"},
    {"BoundThresholdUnderflowsToZero", [](Json& s) { s["march"] = {{"bound_threshold", 1e-50}}; },
     "march.bound_threshold: expected a number > 0, got 1e-50, which is 0 in float"},
    // bounds
    {"BoundUnknownName",
     [](Json& s) {
         s["objects"].push_back(s["objects"][0]);
         s["objects"].push_back(s["objects"][0]);
         s["objects"][2]["bound"] = "cube";
     },
     "objects[2].bound: expected one of none, sphere, box, got \"cube\""},
    {"BoundNamesAreCaseSensitive", [](Json& s) { s["objects"][0]["bound"] = "Sphere"; },
     "objects[0].bound: expected one of none, sphere, box, got \"Sphere\" (did you mean sphere?)"},
    {"BoundEmptyString", [](Json& s) { s["objects"][0]["bound"] = ""; }, "objects[0].bound: expected one of none, sphere, box, got \"\""},
    {"BoundNotString", [](Json& s) { s["objects"][0]["bound"] = 1; }, "objects[0].bound: expected one of none, sphere, box, got 1"},
    {"BoundNull", [](Json& s) { s["objects"][0]["bound"] = nullptr; }, "objects[0].bound: expected one of none, sphere, box, got null"},
    {"BoundArray", [](Json& s) { s["objects"][0]["bound"] = {"sphere"}; },
     "objects[0].bound: expected one of none, sphere, box, got an array of 1 value"},
    {"BoundNameIsTruncated", [](Json& s) { s["objects"][0]["bound"] = std::string(100, 'b'); },
     "objects[0].bound: expected one of none, sphere, box, got \"" + std::string(40, 'b') + "...\""},
    {"MaxStepsFraction", [](Json& s) { s["march"] = {{"max_steps", 10.5}}; }, "march.max_steps: expected an integer in [1, 10000000], got 10.5"},
    // image sizes
    {"WidthZero", [](Json& s) { s["image"] = {{"width", 0}}; }, "image.width: expected an integer in [1, 16384], got 0"},
    {"WidthNegative", [](Json& s) { s["image"] = {{"width", -600}}; }, "image.width: expected an integer in [1, 16384], got -600"},
    {"HeightFraction", [](Json& s) { s["image"] = {{"height", 600.5}}; }, "image.height: expected an integer in [1, 16384], got 600.5"},
    {"WidthTooLarge", [](Json& s) { s["image"] = {{"width", 16385}}; }, "image.width: expected an integer in [1, 16384], got 16385"},
    {"HeightHuge", [](Json& s) { s["image"] = {{"height", 1e30}}; }, "image.height: expected an integer in [1, 16384], got 1e+30"},
    // empty lists, duplicates
    {"NoObjects", [](Json& s) { s["objects"] = Json::array(); }, "objects: expected at least one object"},
    {"NoCameras", [](Json& s) { s["cameras"] = Json::array(); }, "cameras: expected at least one camera"},
    {"DuplicateCameraName",
     [](Json& s) {
         s["cameras"].push_back(s["cameras"][0]);
         s["cameras"].push_back(s["cameras"][0]);
         s["cameras"][1]["name"] = "other";
     },
     "cameras[2].name: duplicate camera name \"main\" (also cameras[0])"},
    // camera directions
    {"ZeroForward", [](Json& s) { s["cameras"][0]["forward"] = {0, 0, 0}; }, "cameras[0].forward: must not be zero"},
    {"NegativeZeroForward", [](Json& s) { s["cameras"][0]["forward"] = {-0.0, 0, -0.0}; }, "cameras[0].forward: must not be zero"},
    {"TinyForward", [](Json& s) { s["cameras"][0]["forward"] = {1e-30, 0, 0}; },
     "cameras[0].forward: expected a length in [1e-18, 1e+18], got 1e-30"},
    {"LookAtEqualsPosition", [](Json& s) { s["cameras"][0] = {{"name", "c"}, {"position", {1, 2, 3}}, {"look_at", {1, 2, 3}}, {"fov_y", 60}}; },
     "cameras[0].look_at: must differ from position"},
    {"LookAtMinusPositionOverflows",
     [](Json& s) { s["cameras"][0] = {{"name", "c"}, {"position", {-3e38, 0, 0}}, {"look_at", {3e38, 0, 0}}, {"fov_y", 60}}; },
     "cameras[0].look_at: expected a length in [1e-18, 1e+18], got inf"},
    {"ForwardAndLookAt", [](Json& s) { s["cameras"][0]["look_at"] = {0, 0, 0}; },
     "cameras[0]: expected exactly one of forward or look_at, got both"},
    {"NeitherForwardNorLookAt", [](Json& s) { s["cameras"][0].erase("forward"); },
     "cameras[0]: expected exactly one of forward or look_at, got neither"},
    {"ZeroUp", [](Json& s) { s["cameras"][0]["up"] = {0, 0, 0}; }, "cameras[0].up: must not be zero"},
    {"UpParallelToForward", [](Json& s) { s["cameras"][0]["up"] = {0, 0, 5}; }, "cameras[0].up: must not be parallel to the view direction"},
    {"UpNearlyParallelToForward", [](Json& s) { s["cameras"][0]["up"] = {0, 1e-5, 1}; },
     "cameras[0].up: must not be parallel to the view direction"},
    {"DefaultUpParallelToForward", [](Json& s) { s["cameras"][0]["forward"] = {0, -2, 0}; },
     "cameras[0].up: required here: the default [0, 1, 0] is parallel to the view direction"},
    // field of view
    {"Fov180", [](Json& s) { s["cameras"][0]["fov_y"] = 180; }, "cameras[0].fov_y: expected a number in (0, 180), got 180"},
    {"FovZero", [](Json& s) { s["cameras"][0]["fov_y"] = 0; }, "cameras[0].fov_y: expected a number in (0, 180), got 0"},
    {"FovNegative", [](Json& s) { s["cameras"][0]["fov_y"] = -30; }, "cameras[0].fov_y: expected a number in (0, 180), got -30"},
    {"FovString", [](Json& s) { s["cameras"][0]["fov_y"] = "60"; }, "cameras[0].fov_y: expected a number in (0, 180), got \"60\""},
    // focal length and mirroring
    {"FocalLengthZero", [](Json& s) { s["cameras"][0]["focal_length"] = 0; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18], got 0"},
    {"FocalLengthNegative", [](Json& s) { s["cameras"][0]["focal_length"] = -1.5; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18], got -1.5"},
    {"FocalLengthTooLong", [](Json& s) { s["cameras"][0]["focal_length"] = 1e19; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18], got 1e+19"},
    {"FocalLengthTooShort", [](Json& s) { s["cameras"][0]["focal_length"] = 1e-19; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18], got 1e-19"},
    {"FocalLengthOverflowsFloat", [](Json& s) { s["cameras"][0]["focal_length"] = 1e300; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18] within float range, got 1e+300"},
    {"FocalLengthString", [](Json& s) { s["cameras"][0]["focal_length"] = "1"; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18], got \"1\""},
    {"FocalLengthNull", [](Json& s) { s["cameras"][0]["focal_length"] = nullptr; },
     "cameras[0].focal_length: expected a number in [1e-18, 1e+18], got null"},
    {"MirroredNumber", [](Json& s) { s["cameras"][0]["mirrored"] = 1; }, "cameras[0].mirrored: expected true or false, got 1"},
    {"MirroredString", [](Json& s) { s["cameras"][0]["mirrored"] = "true"; },
     "cameras[0].mirrored: expected true or false, got \"true\""},
    {"MirroredNull", [](Json& s) { s["cameras"][0]["mirrored"] = nullptr; }, "cameras[0].mirrored: expected true or false, got null"},
    {"MirroredOnSecondCamera",
     [](Json& s) {
         s["cameras"].push_back(s["cameras"][0]);
         s["cameras"][1]["name"] = "other";
         s["cameras"][1]["mirrored"] = "left";
     },
     "cameras[1].mirrored: expected true or false, got \"left\""},
    // sizes and places that overflow float, which bounds and BVHs are computed in
    {"ExtentTimesScaleOverflowsFloat", [](Json& s) { s["objects"][0] = {{"type", "sphere"}, {"params", {3e38}}, {"scale", 3e38}}; },
     "objects[0]: extent 1.8e+77 (2 x bounding radius x scale) is not finite in float"},
    {"TwiceTheRadiusOverflowsFloat", [](Json& s) { s["objects"][0]["params"] = {2e38}; },
     "objects[0]: extent 4e+38 (2 x bounding radius x scale) is not finite in float"},
    {"ObjectSpaceExtentOverflowsFloat", [](Json& s) { s["objects"][0] = {{"type", "torus"}, {"params", {3e38, 3e38}}}; },
     "objects[0].params: extent is not finite in float (torus takes major_radius, minor_radius)"},
    {"BoxDiagonalOverflowsFloat", [](Json& s) { s["objects"][0] = {{"type", "box"}, {"params", {1e20, 1e20, 1e20}}}; },
     "objects[0].params: extent is not finite in float (box takes half_x, half_y, half_z)"},
    {"PositionPlusExtentOverflowsFloat", [](Json& s) { s["objects"][0]["params"] = {1e38}; s["objects"][0]["position"] = {0, 0, -3e38}; },
     "objects[0].position[2]: position plus extent 5e+38 is not finite in float"},
    // a number the file gives as positive that float rounds to 0 (also RadiusUnderflowsToZero)
    {"ScaleUnderflowsFloat", [](Json& s) { s["objects"][0]["scale"] = 1e-50; },
     "objects[0].scale: expected a number > 0, got 1e-50, which is 0 in float"},
    // user strings echoed back are shortened
    {"LongTypeIsTruncated", [](Json& s) { s["objects"][0]["type"] = std::string(1000, 'x'); },
     "objects[0].type: unknown primitive type \"" + std::string(40, 'x') + "...\" (expected one of: sphere, box, round_box, "
     "box_frame, torus, link, capsule, capped_cylinder, cone, octahedron, pyramid, hex_prism, mandelbulb, bevel_box, union, "
     "intersection, subtraction)"},
    {"TruncationKeepsUtf8Whole", [](Json& s) { s["cameras"][0]["fov_y"] = std::string(39, 'a') + "\u00e9\u00e9"; },
     "cameras[0].fov_y: expected a number in (0, 180), got \"" + std::string(39, 'a') + "...\""},
};

class SceneRefusal : public testing::TestWithParam<ErrorCase> {};

TEST_P(SceneRefusal, GivesOneLineMessageNamingThePath) {
    Json document = minimalScene();
    GetParam().edit(document);
    const std::string message = errorFor(document);
    EXPECT_EQ(message, "t.json: " + GetParam().expected);
    EXPECT_EQ(message.find('\n'), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(EveryErrorClass, SceneRefusal, testing::ValuesIn(kErrorCases),
                         [](const testing::TestParamInfo<ErrorCase>& param) { return param.param.name; });

// ---- refusals of the text itself ----

TEST(SceneText, NotJsonGivesParserPositionOnOneLine) {
    EXPECT_EQ(errorForText("{\n  \"cameras\": [1,,2]\n}"),
              "t.json: not valid JSON: parse error at line 2, column 17: syntax error while parsing value - "
              "unexpected ','; expected '[', '{', or a literal");
}

TEST(SceneText, ParserMessageQuotingANewlineStaysOneLine) {
    const std::string message = errorForText("{\"name\": \"two\nlines\"}");
    EXPECT_TRUE(message.starts_with("t.json: not valid JSON: parse error at line 2, column 0: ")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(SceneText, LongParserMessageIsTruncated) {
    const std::string message = errorForText("{\"a\": 1" + std::string(5000, '9') + "e999999}");
    EXPECT_TRUE(message.starts_with("t.json: not valid JSON: number overflow parsing '1999")) << message;
    EXPECT_LT(message.size(), 300u);
}

TEST(SceneText, EmptyTextIsNotJson) {
    EXPECT_TRUE(errorForText("").starts_with("t.json: not valid JSON: parse error at line 1, column 1: "));
}

TEST(SceneText, NumberTooLargeForDoubleIsNotJson) {
    EXPECT_EQ(errorForText(R"({"objects": [1e400]})"), "t.json: not valid JSON: number overflow parsing '1e400'");
}

TEST(SceneText, TopLevelMustBeAnObject) {
    EXPECT_EQ(errorForText("[]"), "t.json: top level: expected an object, got an array of 0 values");
    EXPECT_EQ(errorForText("3"), "t.json: top level: expected an object, got 3");
    EXPECT_EQ(errorForText("\"scene\""), "t.json: top level: expected an object, got \"scene\"");
}

TEST(SceneText, SourceNameWithNewlineStaysOneLine) {
    EXPECT_EQ(errorForText("[]", "odd\nname.json"), "odd\\x0Aname.json: top level: expected an object, got an array of 0 values");
    EXPECT_EQ(errorForText("{", "odd\nname.json").find('\n'), std::string::npos);
}

TEST(SceneText, SourceNameThatIsNotUtf8IsEscaped) {
    EXPECT_EQ(errorForText("[]", "odd\xFFname.json"), "odd\\xFFname.json: top level: expected an object, got an array of 0 values");
}

// nlohmann's parser quotes the bytes it stopped at; a file that is not UTF-8 must not put them,
// raw, into the message (a terminal would print garbage, a log would not be UTF-8).
TEST(SceneText, ParserMessageEscapesBytesThatAreNotUtf8) {
    EXPECT_EQ(errorForText("{\"name\": \"a\xFF\"}"),
              "t.json: not valid JSON: parse error at line 1, column 12: syntax error while parsing value - "
              "invalid string: ill-formed UTF-8 byte; last read: '\"a\\xFF'");
    // An overlong encoding and a lone lead byte: each escaped byte by byte.
    for (const std::string bad : {"\xC0\xAF", "\xE2\x82", "\xED\xA0\x80", "\xF4\x90\x80\x80"}) {
        const std::string message = errorForText("{\"name\": \"" + bad + "\"}");
        EXPECT_TRUE(message.find("last read: '\"\\x") != std::string::npos) << message;
        for (char c : message) EXPECT_LT(static_cast<unsigned char>(c), 0x80) << message;
    }
}

// nlohmann's parser takes a NUL byte for the end of the input: without a check the rest of the
// file would be ignored, or a NUL inside a value read as "unexpected end of input".
TEST(SceneText, NulByteIsRefusedWithItsOffset) {
    const std::string valid = minimalScene().dump();
    EXPECT_NO_THROW(parseScene(valid, "t.json"));
    EXPECT_EQ(errorForText(valid + std::string(1, '\0') + "garbage{{{"),
              "t.json: byte offset " + std::to_string(valid.size()) + ": NUL byte (expected JSON text)");
    EXPECT_EQ(errorForText(std::string("{\"na\0me\": 1}", 13)), "t.json: byte offset 4: NUL byte (expected JSON text)");
    EXPECT_EQ(errorForText(valid + std::string(1, '\0')),
              "t.json: byte offset " + std::to_string(valid.size()) + ": NUL byte (expected JSON text)");
}

// A key given twice would otherwise keep one value silently, as a misspelt field would vanish.
TEST(SceneText, KeyGivenTwiceIsRefused) {
    EXPECT_EQ(errorForText(R"({"objects": [], "objects": []})"), "t.json: objects: field given twice");
    Json scene = minimalScene();
    std::string text = scene.dump();
    const std::string params = R"("params":[1])";
    text.replace(text.find(params), params.size(), params + R"(,"scale":1,"color":[1,1,1],"scale":2)");
    EXPECT_EQ(errorForText(text), "t.json: objects[0].scale: field given twice");
    EXPECT_EQ(errorForText(R"({"image": {"width": 1, "height": 2, "height": 3, "width": 4}})"), "t.json: image.height: field given twice");
    EXPECT_EQ(errorForText(R"({"cameras": [{}, {"a": {"b": 1, "b": 2}}]})"), "t.json: cameras[1].a.b: field given twice");
}

// Objects of more than a few keys are checked by sorting; still the first repeat in file order.
TEST(SceneText, KeyGivenTwiceInALargeObjectNamesTheFirstRepeat) {
    std::string text = "{";
    for (int i = 0; i < 100; ++i) text += "\"k" + std::to_string(i) + "\": 0, ";
    text += R"("k70": 1, "k3": 1, "k70": 2})";
    EXPECT_EQ(errorForText(text), "t.json: k70: field given twice");
}

// A million distinct keys: nlohmann's ordered_json parser searched the keys so far for each new
// one (0.5 s for 25k keys, 9.8 s for 100k, a quarter of an hour for these), so a 10 MB file
// hung the loader. Now it is read in about a second; this test hangs if the search returns.
TEST(SceneText, MillionKeysAreReadInLinearTime) {
    constexpr int kKeys = 1'000'000;
    std::string text = "{";
    text.reserve(std::size_t{kKeys} * 12);
    for (int i = 0; i < kKeys; ++i) text += "\"k" + std::to_string(i) + "\":0,";
    text.back() = '}';
    EXPECT_EQ(errorForText(text),
              "t.json: k0: unknown field (expected one of: name, image, march, background, cameras, objects)");
    text.back() = ',';
    text += R"("k999998":1})";
    EXPECT_EQ(errorForText(text), "t.json: k999998: field given twice");
}

// The count is checked before any element: element 0 here would fail as "expected an object".
TEST(SceneText, ObjectCountAboveLimitIsRefusedBeforeElements) {
    std::string text = R"({"cameras": [{"name": "c", "position": [0, 0, 3], "forward": [0, 0, -1], "fov_y": 60}], "objects": [0)";
    text.reserve(text.size() + 2 * kMaxSceneObjects + 4);
    for (std::size_t i = 0; i < kMaxSceneObjects; ++i) text += ",0";
    text += "]}";
    EXPECT_EQ(errorForText(text), "t.json: objects: expected at most " + std::to_string(kMaxSceneObjects) + " objects, got " +
                                  std::to_string(kMaxSceneObjects + 1));
}

// Objects are read as the parse reaches them, but a refusal among them waits: the JSON's validity,
// then the fields read before the objects, decide first, as when the whole document was read.
TEST(SceneText, RefusalAmongObjectsComesAfterEarlierChecks) {
    const std::string camera = R"({"name": "c", "position": [0, 0, 3], "forward": [0, 0, -1], "fov_y": 60})";
    const std::string objects = R"("objects": [{"type": "sphere", "params": [1]}, {"type": "sphre", "params": [1]}])";
    EXPECT_TRUE(errorForText("{" + objects + R"(, "cameras": [)" + camera + "]}").starts_with("t.json: objects[1].type: unknown primitive type"));
    EXPECT_EQ(errorForText("{" + objects + R"(, "image": {"width": 0}, "cameras": [)" + camera + "]}"),
              "t.json: image.width: expected an integer in [1, 16384], got 0");
    EXPECT_EQ(errorForText("{" + objects + "}"), "t.json: cameras: missing required field");
    EXPECT_EQ(errorForText("{" + objects + R"(, "colour": 1})"),
              "t.json: colour: unknown field (expected one of: name, image, march, background, cameras, objects)");
    EXPECT_TRUE(errorForText("{" + objects + R"(, "cameras": [)" + camera + "]").starts_with("t.json: not valid JSON: ")) << "truncated";
    // Later objects are read no further, but counted: a count over the limit still decides first.
    EXPECT_TRUE(errorForText("{" + objects.substr(0, objects.size() - 1) + R"(, {"type": "sphere"}], "cameras": [)" + camera + "]}")
                    .starts_with("t.json: objects[1].type: unknown primitive type"));
}

// ---- what a valid scene reads as ----

TEST(SceneDefaults, OptionalFieldsTakeDocumentedDefaults) {
    const Scene scene = parsed(minimalScene());
    EXPECT_EQ(scene.name, "t");
    EXPECT_EQ(scene.width, 600u);
    EXPECT_EQ(scene.height, 600u);
    EXPECT_EQ(scene.march.hitEpsilon, 0.001f);
    EXPECT_EQ(scene.march.maxDistance, 1000.0f);
    EXPECT_EQ(scene.march.maxSteps, 100000u);
    EXPECT_EQ(scene.march.boundThreshold, 0.001f);
    EXPECT_EQ(scene.background, glm::vec3(1.0f));
    ASSERT_EQ(scene.cameras.size(), 1u);
    EXPECT_EQ(scene.cameras[0].up, glm::vec3(0.0f, 1.0f, 0.0f));
    ASSERT_EQ(scene.objects.size(), 1u);
    const SceneObject& object = scene.objects[0];
    EXPECT_EQ(object.type, PrimitiveType::Sphere);
    EXPECT_EQ(object.params, std::vector<float>{1.0f});
    EXPECT_EQ(object.position, glm::vec3(0.0f));
    EXPECT_EQ(object.rotationDegrees, glm::vec3(0.0f));
    EXPECT_EQ(object.scale, 1.0f);
    EXPECT_EQ(object.color, glm::vec3(1.0f));
    EXPECT_EQ(object.bound, BoundKind::None);
}

TEST(SceneDefaults, PartialImageAndMarchKeepOtherDefaults) {
    Json document = minimalScene();
    document["image"] = {{"height", 200}};
    document["march"] = {{"max_steps", 64}};
    const Scene scene = parsed(document);
    EXPECT_EQ(scene.width, 600u);
    EXPECT_EQ(scene.height, 200u);
    EXPECT_EQ(scene.march.hitEpsilon, 0.001f);
    EXPECT_EQ(scene.march.maxSteps, 64u);
    EXPECT_EQ(scene.march.boundThreshold, 0.001f);
}

TEST(SceneDefaults, BoundThresholdAloneKeepsOtherMarchDefaults) {
    Json document = minimalScene();
    document["march"] = {{"bound_threshold", 0.25}};
    const Scene scene = parsed(document);
    EXPECT_EQ(scene.march.boundThreshold, 0.25f);
    EXPECT_EQ(scene.march.hitEpsilon, 0.001f);
    EXPECT_EQ(scene.march.maxDistance, 1000.0f);
    EXPECT_EQ(scene.march.maxSteps, 100000u);
}

TEST(SceneDefaults, NameDefaultsToSourceStemAndFieldOverridesIt) {
    EXPECT_EQ(parseScene(minimalScene().dump(), "scenes/dir/chain.link.json").name, "chain.link");
    Json named = minimalScene();
    named["name"] = "given";
    EXPECT_EQ(parseScene(named.dump(), "scenes/x.json").name, "given");
}

TEST(SceneValues, AllFieldsAreRead) {
    const Scene scene = parsed(Json::parse(R"({
        "name": "all", "image": {"width": 320, "height": 16384},
        "march": {"hit_epsilon": 0.0005, "max_distance": 50, "max_steps": 10000000, "bound_threshold": 0.125},
        "background": [0, 0.5, 1],
        "cameras": [{"name": "c", "position": [1, 2, 3], "forward": [0, 0, -2], "up": [1, 0, 0], "fov_y": 179.5,
                     "focal_length": 2.5, "mirrored": true}],
        "objects": [{"type": "round_box", "params": [1, 2, 3, 0], "position": [4, 5, 6], "rotation": [10, 20, 30],
                     "scale": 0.5, "color": [0.25, 0.5, 0.75], "bound": "box"}]
    })"));
    EXPECT_EQ(scene.name, "all");
    EXPECT_EQ(scene.width, 320u);
    EXPECT_EQ(scene.height, 16384u);
    EXPECT_EQ(scene.march.hitEpsilon, 0.0005f);
    EXPECT_EQ(scene.march.maxDistance, 50.0f);
    EXPECT_EQ(scene.march.maxSteps, 10000000u);
    EXPECT_EQ(scene.march.boundThreshold, 0.125f);
    EXPECT_EQ(scene.background, glm::vec3(0.0f, 0.5f, 1.0f));
    const Camera& camera = scene.cameras.at(0);
    EXPECT_EQ(camera.position, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(camera.forward, glm::vec3(0.0f, 0.0f, -2.0f)) << "forward is kept as written, so that it writes back the same";
    EXPECT_EQ(camera.up, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(camera.fovYDegrees, 179.5f);
    EXPECT_EQ(camera.focalLength, 2.5f);
    EXPECT_TRUE(camera.mirrored);
    const SceneObject& object = scene.objects.at(0);
    EXPECT_EQ(object.type, PrimitiveType::RoundBox);
    EXPECT_EQ(object.params, (std::vector<float>{1.0f, 2.0f, 3.0f, 0.0f}));
    EXPECT_EQ(object.position, glm::vec3(4.0f, 5.0f, 6.0f));
    EXPECT_EQ(object.rotationDegrees, glm::vec3(10.0f, 20.0f, 30.0f));
    EXPECT_EQ(object.scale, 0.5f);
    EXPECT_EQ(object.color, glm::vec3(0.25f, 0.5f, 0.75f));
    EXPECT_EQ(object.bound, BoundKind::Box);
}

TEST(SceneValues, EachBoundNameGivesItsKind) {
    Json document = minimalScene();
    document["objects"] = Json::array();
    for (const char* name : {"none", "sphere", "box"}) document["objects"].push_back({{"type", "sphere"}, {"params", {1}}, {"bound", name}});
    document["objects"].push_back({{"type", "sphere"}, {"params", {1}}});
    const Scene scene = parsed(document);
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[0].bound, BoundKind::None);
    EXPECT_EQ(scene.objects[1].bound, BoundKind::Sphere);
    EXPECT_EQ(scene.objects[2].bound, BoundKind::Box);
    EXPECT_EQ(scene.objects[3].bound, BoundKind::None) << "omitted bound";
}

TEST(SceneValues, IntegralFloatsAreIntegers) {
    Json document = minimalScene();
    document["image"] = {{"width", 640.0}, {"height", 4.8e2}};
    const Scene scene = parsed(document);
    EXPECT_EQ(scene.width, 640u);
    EXPECT_EQ(scene.height, 480u);
}

TEST(SceneValues, InclusiveLowerBoundsAcceptZero) {
    Json document = minimalScene();
    document["objects"][0] = {{"type", "link"}, {"params", {0, 0.5, 0.1}}, {"color", {0, 0, 0}}};
    document["background"] = {0, 0, 0};
    const Scene scene = parsed(document);
    EXPECT_EQ(scene.objects[0].params, (std::vector<float>{0.0f, 0.5f, 0.1f}));
    EXPECT_EQ(scene.objects[0].color, glm::vec3(0.0f));
}

// Doubles just above FLT_MAX still round to it (the writer prints FLT_MAX as 3.4028235e+38, which
// is one of them); from 2^128 - 2^103 on they round to infinity.
TEST(SceneValues, FloatRangeEndsWhereRoundingReachesInfinity) {
    Json document = minimalScene();
    document["objects"][0]["position"] = {3.4028235e38, -0x1.fffffefffffffp127, 0};
    EXPECT_EQ(parsed(document).objects[0].position,
              glm::vec3(std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(), 0.0f));
    document["objects"][0]["position"] = {0x1.ffffffp127, 0, 0};
    EXPECT_EQ(errorFor(document), "t.json: objects[0].position[0]: expected a number within float range, got 3.4028235677973366e+38");
}

// The extent check refuses only what overflows: the largest objects that fit load and write back.
TEST(SceneValues, LargestObjectsThatFitInFloatLoad) {
    Json document = minimalScene();
    document["objects"][0] = {{"type", "sphere"}, {"params", {1e38}}, {"position", {1.4e38, -1.4e38, 0}}};
    document["objects"].push_back({{"type", "torus"}, {"params", {1e37, 1e37}}, {"scale", 8.5}});
    document["objects"].push_back({{"type", "sphere"}, {"params", {1}}, {"scale", 1.7e38}});
    const Scene scene = parsed(document);
    EXPECT_EQ(scene.objects[0].params[0], 1e38f);
    expectSameScene(parseScene(sceneToJson(scene), "t.json"), scene);
}

TEST(SceneValues, MandelbulbMayOmitParams) {
    Json document = minimalScene();
    document["objects"] = {{{"type", "mandelbulb"}}, {{"type", "mandelbulb"}, {"params", Json::array()}}};
    const Scene scene = parsed(document);
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].type, PrimitiveType::Mandelbulb);
    EXPECT_TRUE(scene.objects[0].params.empty());
    EXPECT_TRUE(scene.objects[1].params.empty());
}

TEST(SceneValues, LookAtBecomesForwardFromPosition) {
    Json document = minimalScene();
    document["cameras"][0] = {{"name", "c"}, {"position", {1, 2, 3}}, {"look_at", {4, 6, 3}}, {"fov_y", 45}};
    const Scene scene = parsed(document);
    const Camera& camera = scene.cameras.at(0);
    EXPECT_EQ(camera.forward, glm::vec3(3.0f, 4.0f, 0.0f));
    EXPECT_EQ(camera.position, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_EQ(camera.focalLength, 1.0f) << "look_at - position gives a direction, not a focal length";
    EXPECT_FALSE(camera.mirrored);
}

// Straight down with a small tilt (the link scene's "top" camera) is not "parallel".
TEST(SceneValues, UpAtSmallAngleToForwardIsAccepted) {
    Json document = minimalScene();
    document["cameras"][0]["forward"] = {0, -10, -0.01};
    EXPECT_EQ(parsed(document).cameras[0].forward, glm::vec3(0.0f, -10.0f, -0.01f));
}

TEST(SceneValues, TenObjectsLoadInOrder) {
    Json document = minimalScene();
    document["objects"] = Json::array();
    for (int i = 0; i < 10; ++i) {
        document["objects"].push_back({{"type", i % 2 == 0 ? "sphere" : "octahedron"}, {"params", {0.1 * (i + 1)}}, {"position", {i, 0, 0}}});
    }
    const Scene scene = parsed(document);
    ASSERT_EQ(scene.objects.size(), 10u);
    for (std::size_t i = 0; i < 10; ++i) {
        const float x = static_cast<float>(i);
        EXPECT_EQ(scene.objects[i].type, i % 2 == 0 ? PrimitiveType::Sphere : PrimitiveType::Octahedron);
        EXPECT_EQ(scene.objects[i].params, std::vector<float>{static_cast<float>(0.1 * (x + 1.0f))});
        EXPECT_EQ(scene.objects[i].position, glm::vec3(x, 0.0f, 0.0f));
    }
}

// ---- writer ----

Scene awkwardScene() {
    Scene scene;
    scene.name = "awkward \"quoted\" \u00e9";
    scene.width = 1;
    scene.height = 16384;
    scene.march = {.hitEpsilon = 1e-7f, .maxDistance = 3.4e38f, .maxSteps = 10000000, .boundThreshold = 7.038531e-26f};
    scene.background = {0.1f, 0.0f, 1.0f};
    scene.cameras.push_back({.name = "a", .position = {0.9f, -0.35f, 1e-7f}, .forward = {-0.35f, -0.2f, -1.0f},
                             .up = {0.1f, 1.0f, 0.0f}, .fovYDegrees = 0.1f, .focalLength = glm::length(glm::vec3(-0.35f, -0.2f, -1.0f)),
                             .mirrored = true});
    scene.cameras.push_back({.name = "b", .position = {-0.0f, 1e30f, -1e-38f}, .forward = {1e-18f, 1e18f, 0.3f},
                             .up = {0.0f, 0.0f, -1.0f}, .fovYDegrees = 179.99f, .focalLength = 1e-18f});
    scene.cameras.push_back({.name = "c", .forward = {0.0f, 0.0f, -1.0f}, .focalLength = 1e18f});
    scene.objects.push_back({.type = PrimitiveType::Cone, .bound = BoundKind::Box, .params = {89.99999f, 1e-7f}, .position = {0.1f, 0.2f, 0.3f},
                             .rotationDegrees = {-0.35f, 359.9f, 1e-45f}, .scale = 0.1f, .color = {0.1f, 0.7f, 1.0f}});
    // 7.038531e-26f is the float whose shortest decimal form reads back wrong through a double.
    scene.objects.push_back({.type = PrimitiveType::Mandelbulb, .bound = BoundKind::Sphere, .params = {}, .position = {7.038531e-26f, -7.038531e-26f, 0.0f},
                             .rotationDegrees = {std::numeric_limits<float>::max(), std::numeric_limits<float>::min(),
                                                 std::numeric_limits<float>::denorm_min()},
                             .scale = 7.038531e-26f, .color = {0.0f, 0.5f, 0.3333333f}});
    return scene;
}

TEST(SceneWriter, RoundTripIsExactFieldByField) {
    const Scene scene = awkwardScene();
    const Scene back = parseScene(sceneToJson(scene), "ignored.json");
    expectSameScene(back, scene);
}

TEST(SceneWriter, RoundTripIsExactForRandomFloats) {
    Scene scene = parsed(minimalScene());
    std::mt19937 random(12345);
    std::uniform_int_distribution<std::uint32_t> bits;
    const auto randomFinite = [&] {
        for (;;) {
            const float f = std::bit_cast<float>(bits(random));
            if (std::isfinite(f)) return f;
        }
    };
    scene.objects.resize(5000, scene.objects[0]);
    for (SceneObject& object : scene.objects) {
        object.position = {randomFinite(), randomFinite(), randomFinite()};
        object.rotationDegrees = {randomFinite(), randomFinite(), randomFinite()};
    }
    for (int i = 0; i < 1000; ++i) {
        Camera camera = scene.cameras[0];
        camera.name = "c" + std::to_string(i);
        do camera.focalLength = std::abs(randomFinite());
        while (!(camera.focalLength >= 1e-18f && camera.focalLength <= 1e18f));
        camera.mirrored = i % 2 == 0;
        scene.cameras.push_back(camera);
    }
    expectSameScene(parseScene(sceneToJson(scene), "t.json"), scene);
}

TEST(SceneWriter, WritesEveryFieldAndForwardNotLookAt) {
    Json document = minimalScene();
    document["cameras"][0] = {{"name", "c"}, {"position", {0, 0, 5}}, {"look_at", {0, 0, 0}}, {"fov_y", 60}};
    const Json written = Json::parse(sceneToJson(parsed(document)));
    const auto keysOf = [](const Json& object) {
        std::vector<std::string> keys;
        for (const auto& [key, value] : object.items()) keys.push_back(key);
        return keys;
    };
    using Keys = std::vector<std::string>;
    EXPECT_EQ(keysOf(written), (Keys{"name", "image", "march", "background", "cameras", "objects"}));
    EXPECT_EQ(keysOf(written["image"]), (Keys{"width", "height"}));
    EXPECT_EQ(keysOf(written["march"]), (Keys{"hit_epsilon", "max_distance", "max_steps", "bound_threshold", "relaxation"}));
    EXPECT_EQ(keysOf(written["cameras"][0]), (Keys{"name", "position", "forward", "up", "fov_y", "focal_length", "mirrored"}));
    EXPECT_EQ(written["cameras"][0]["focal_length"], 1) << "the default is written too";
    EXPECT_EQ(written["cameras"][0]["mirrored"], false);
    EXPECT_EQ(written["cameras"][0]["forward"], Json::parse("[0, 0, -5]"));
    EXPECT_EQ(keysOf(written["objects"][0]), (Keys{"type", "params", "position", "rotation", "scale", "color", "bound"}));
    EXPECT_EQ(written["objects"][0]["type"], "sphere");
    EXPECT_EQ(written["objects"][0]["bound"], "none") << "the default is written too";
    EXPECT_EQ(written["march"]["bound_threshold"], 0.001);
}

TEST(SceneWriter, ShortFormsOneCameraAndOneObjectPerLine) {
    Scene scene = parsed(minimalScene());
    scene.objects[0].position = {0.1f, -0.35f, 1e-7f};
    scene.objects.push_back(scene.objects[0]);
    scene.objects[1].bound = BoundKind::Sphere;
    scene.march.boundThreshold = 0.05f;
    scene.cameras.push_back(scene.cameras[0]);
    scene.cameras[1].name = "second";
    scene.cameras[1].focalLength = 2.5f;
    scene.cameras[1].mirrored = true;
    EXPECT_EQ(sceneToJson(scene),
              "{\n"
              "  \"name\": \"t\",\n"
              "  \"image\": {\"width\": 600, \"height\": 600},\n"
              "  \"march\": {\"hit_epsilon\": 0.001, \"max_distance\": 1000, \"max_steps\": 100000, \"bound_threshold\": 0.05, \"relaxation\": 0},\n"
              "  \"background\": [1, 1, 1],\n"
              "  \"cameras\": [\n"
              "    {\"name\": \"main\", \"position\": [0, 0, 3], \"forward\": [0, 0, -1], \"up\": [0, 1, 0], \"fov_y\": 60, "
              "\"focal_length\": 1, \"mirrored\": false},\n"
              "    {\"name\": \"second\", \"position\": [0, 0, 3], \"forward\": [0, 0, -1], \"up\": [0, 1, 0], \"fov_y\": 60, "
              "\"focal_length\": 2.5, \"mirrored\": true}\n"
              "  ],\n"
              "  \"objects\": [\n"
              "    {\"type\": \"sphere\", \"params\": [1], \"position\": [0.1, -0.35, 1e-07], \"rotation\": [0, 0, 0], "
              "\"scale\": 1, \"color\": [1, 1, 1], \"bound\": \"none\"},\n"
              "    {\"type\": \"sphere\", \"params\": [1], \"position\": [0.1, -0.35, 1e-07], \"rotation\": [0, 0, 0], "
              "\"scale\": 1, \"color\": [1, 1, 1], \"bound\": \"sphere\"}\n"
              "  ]\n"
              "}\n");
}

TEST(SceneWriter, RoundTripKeepsEveryBoundKind) {
    Scene scene = parsed(minimalScene());
    scene.march.boundThreshold = 0.3f;
    scene.objects = {scene.objects[0], scene.objects[0], scene.objects[0]};
    scene.objects[0].bound = BoundKind::Box;
    scene.objects[1].bound = BoundKind::None;
    scene.objects[2].bound = BoundKind::Sphere;
    const Scene back = parseScene(sceneToJson(scene), "t.json");
    expectSameScene(back, scene);
    ASSERT_EQ(back.objects.size(), 3u);
    EXPECT_EQ(back.objects[0].bound, BoundKind::Box);
    EXPECT_EQ(back.objects[1].bound, BoundKind::None);
    EXPECT_EQ(back.objects[2].bound, BoundKind::Sphere);
    EXPECT_EQ(back.march.boundThreshold, 0.3f);
}

TEST(SceneWriter, EscapesNames) {
    Scene scene = parsed(minimalScene());
    scene.name = "say \"hi\"\n\\";
    scene.cameras[0].name = "tab\there";
    const Json written = Json::parse(sceneToJson(scene));
    EXPECT_EQ(written["name"], "say \"hi\"\n\\");
    EXPECT_EQ(written["cameras"][0]["name"], "tab\there");
}

// JSON has no NaN: the writer emits null, so loading the file names the bad field.
TEST(SceneWriter, NonFiniteNumbersAreWrittenAsNull) {
    Scene scene = parsed(minimalScene());
    scene.objects[0].position.y = std::numeric_limits<float>::quiet_NaN();
    scene.objects[0].scale = std::numeric_limits<float>::infinity();
    const std::string text = sceneToJson(scene);
    EXPECT_NE(text.find("\"position\": [0, null, 0]"), std::string::npos) << text;
    EXPECT_NE(text.find("\"scale\": null"), std::string::npos) << text;
    EXPECT_EQ(errorForText(text), "t.json: objects[0].position[1]: expected a number, got null");
}

fs::path freshTemporaryDirectory(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("hart_scene_json_test_" + name + "_" + std::to_string(std::random_device{}()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(SceneWriter, SaveThenLoadGivesTheSceneAndNoStrayFiles) {
    const fs::path dir = freshTemporaryDirectory("save");
    const fs::path file = dir / "saved.json";
    Scene scene = awkwardScene();
    saveScene(scene, file);
    saveScene(scene, file); // replacing an existing file works too
    expectSameScene(loadScene(file), scene);
    std::vector<fs::path> entries(fs::directory_iterator(dir), fs::directory_iterator{});
    EXPECT_EQ(entries, std::vector<fs::path>{file});
    fs::remove_all(dir);
}

// ---- files ----

TEST(SceneFile, MissingFileCannotBeRead) {
    const fs::path missing = kScenesDir / "no_such_scene.json";
    try {
        loadScene(missing);
        FAIL() << "loaded a missing file";
    } catch (const SceneError& error) {
        EXPECT_EQ(std::string(error.what()), missing.string() + ": cannot read file: No such file or directory");
    }
}

TEST(SceneFile, DirectoryCannotBeRead) {
    try {
        loadScene(kScenesDir);
        FAIL() << "loaded a directory";
    } catch (const SceneError& error) {
        EXPECT_EQ(std::string(error.what()), kScenesDir.string() + ": cannot read file: Is a directory");
    }
}

// A file big enough to claim ~10^7 objects is refused by its size before a byte is read (the
// file is sparse: it takes no disk).
TEST(SceneFile, FileLargerThanTheLimitIsRefusedBeforeReading) {
    const fs::path dir = fs::temp_directory_path() / ("hart_huge_scene_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path huge = dir / "huge.json";
    std::ofstream(huge).put('{');
    fs::resize_file(huge, kMaxSceneFileBytes + (std::uint64_t{512} << 20));
    try {
        loadScene(huge);
        ADD_FAILURE() << "loaded a file over kMaxSceneFileBytes";
    } catch (const SceneError& error) {
        EXPECT_EQ(std::string(error.what()), huge.string() + ": file is 1536 MiB, more than the 1024 MiB limit for a scene file (kMaxSceneFileBytes)");
    }
    fs::remove_all(dir);
}

TEST(SceneFile, NameDefaultsToFileStem) {
    EXPECT_EQ(loadScene(kScenesDir / "good" / "minimal.json").name, "minimal");
}

std::vector<fs::path> jsonFilesIn(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(GoodCorpus, EveryFileLoads) {
    const std::vector<fs::path> files = jsonFilesIn(kScenesDir / "good");
    EXPECT_GE(files.size(), 3u);
    for (const fs::path& file : files) {
        EXPECT_NO_THROW(loadScene(file)) << file;
    }
}

TEST(GoodCorpus, EveryPrimitiveSceneUsesEveryType) {
    const Scene scene = loadScene(kScenesDir / "good" / "every_primitive.json");
    std::set<PrimitiveType> used;
    for (const SceneObject& object : scene.objects) used.insert(object.type);
    std::set<PrimitiveType> all;
    for (const PrimitiveInfo& info : allPrimitives()) all.insert(info.type);
    EXPECT_EQ(used, all);
}

TEST(GoodCorpus, LinkSceneTopCameraLooksAtOrigin) {
    const Scene scene = loadScene(kScenesDir / "good" / "link.json");
    const Camera* top = scene.findCamera("top");
    ASSERT_NE(top, nullptr);
    EXPECT_EQ(top->forward, glm::vec3(0.0f, -10.0f, -0.01f));
    const Camera* close = scene.findCamera("close");
    ASSERT_NE(close, nullptr);
    EXPECT_EQ(close->forward, glm::vec3(-0.35f, -0.2f, -1.0f));
    EXPECT_EQ(scene.objects.at(0).type, PrimitiveType::Link);
}

TEST(GoodCorpus, BoundsSceneGivesEachKindAndTheThreshold) {
    const Scene scene = loadScene(kScenesDir / "good" / "bounds.json");
    EXPECT_EQ(scene.march.boundThreshold, 0.01f);
    EXPECT_EQ(scene.march.hitEpsilon, 0.001f) << "other march fields keep their defaults";
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[0].bound, BoundKind::Sphere);
    EXPECT_EQ(scene.objects[1].bound, BoundKind::Box);
    EXPECT_EQ(scene.objects[2].bound, BoundKind::None);
    EXPECT_EQ(scene.objects[3].bound, BoundKind::None) << "omitted bound";
    expectSameScene(parseScene(sceneToJson(scene), "bounds.json"), scene);
}

// file name -> message after "<path>: ", from the corpus manifest shared with tests/cli_tests.cmake.
std::map<std::string, std::string> expectedErrors() {
    std::ifstream in(kScenesDir / "bad" / "expected_errors.txt");
    EXPECT_TRUE(in) << "cannot open expected_errors.txt";
    std::map<std::string, std::string> expected;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line.starts_with('#')) continue;
        EXPECT_EQ(line.find(';'), std::string::npos) << "CMake would split: " << line;
        const std::size_t space = line.find(' ');
        EXPECT_NE(space, std::string::npos) << line;
        if (space == std::string::npos) continue;
        EXPECT_TRUE(expected.emplace(line.substr(0, space), line.substr(space + 1)).second) << "listed twice: " << line;
    }
    return expected;
}

TEST(BadCorpus, EveryFileFailsWithItsListedMessage) {
    const std::map<std::string, std::string> expected = expectedErrors();
    std::set<std::string> seen;
    for (const fs::path& file : jsonFilesIn(kScenesDir / "bad")) {
        const std::string name = file.filename().string();
        seen.insert(name);
        const auto it = expected.find(name);
        if (it == expected.end()) {
            ADD_FAILURE() << name << " has no line in expected_errors.txt";
            continue;
        }
        std::string want = file.string() + ": " + it->second;
        const bool prefixOnly = want.ends_with("...");
        if (prefixOnly) want.resize(want.size() - 3);
        try {
            loadScene(file);
            ADD_FAILURE() << name << " loaded";
        } catch (const SceneError& error) {
            const std::string message = error.what();
            if (prefixOnly) {
                EXPECT_TRUE(message.starts_with(want)) << message;
            } else {
                EXPECT_EQ(message, want);
            }
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }
    for (const auto& [name, message] : expected) EXPECT_TRUE(seen.contains(name)) << name << " is listed but missing";
    EXPECT_GE(seen.size(), 40u);
}

// ---- docs/scene-format.md ----

std::string shortestText(float value) {
    char text[32];
    return {text, std::to_chars(text, text + sizeof text, value).ptr};
}

// The primitives table row the docs must hold for one primitive, built from primitive_table.
std::string docRow(const PrimitiveInfo& info) {
    std::string params;
    for (const ParamSpec& spec : info.params) {
        params += params.empty() ? "" : ", ";
        params += "`" + std::string(spec.name) + "` ";
        if (std::isinf(spec.upper)) {
            params += (spec.lowerInclusive ? ">= " : "> ") + shortestText(spec.lower);
        } else {
            params += std::string("in ") + (spec.lowerInclusive ? "[" : "(") + shortestText(spec.lower) + ", " +
                      shortestText(spec.upper) + ")";
        }
    }
    return "| `" + std::string(info.name) + "` | " + (params.empty() ? "none" : params) + " | " +
           std::string(info.description) + " |";
}

TEST(SceneFormatDoc, PrimitiveTableMatchesPrimitiveTableCpp) {
    std::ifstream in(fs::path(HART_TEST_DATA_DIR) / ".." / "docs" / "scene-format.md");
    ASSERT_TRUE(in) << "cannot open docs/scene-format.md";
    std::vector<std::string> rows;
    bool inPrimitives = false;
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("#")) inPrimitives = line == "### Primitives";
        if (inPrimitives && line.starts_with("| `")) rows.push_back(line);
    }
    std::vector<std::string> expected;
    for (const PrimitiveInfo& info : allPrimitives()) expected.push_back(docRow(info));
    EXPECT_EQ(rows, expected);
}

} // namespace
} // namespace hart
