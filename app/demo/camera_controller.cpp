#include "demo/camera_controller.h"

#include <algorithm>
#include <cmath>

#include "render/camera.h"
#include "scene/scene_json.h"

namespace hart {
namespace {

constexpr float kMinDistance = 1e-4f;
constexpr float kMaxElevation = glm::radians(88.0f); // keeps forward off the up axis: the basis stays defined

// Rodrigues' rotation of v about the unit axis by angle radians.
glm::vec3 rotate(glm::vec3 v, glm::vec3 axis, float angle) {
    const float c = std::cos(angle);
    const float s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0f - c);
}

} // namespace

CameraController::CameraController(const Camera& start, float pivotDistance)
    : current(start), distance(std::max(pivotDistance, kMinDistance)) {}

glm::vec3 CameraController::pivot() const { return current.position + glm::normalize(current.forward) * distance; }

void CameraController::turn(glm::vec2 radians) {
    const float length = glm::length(current.forward);
    const glm::vec3 up = glm::normalize(current.up);
    glm::vec3 direction = current.forward / length;
    // A positive angle about up turns d towards cross(up, d): the image's right when mirrored
    // (the paper's basis), its left otherwise (cameraBasis).
    direction = rotate(direction, up, current.mirrored ? radians.x : -radians.x);
    const float elevation = std::asin(std::clamp(glm::dot(direction, up), -1.0f, 1.0f));
    const float target = std::clamp(elevation + radians.y, -kMaxElevation, kMaxElevation);
    const glm::vec3 side = glm::normalize(glm::cross(up, direction));
    direction = glm::normalize(rotate(direction, -side, target - elevation)); // about -cross(up, d): towards up
    current.forward = direction * length;
    hasMoved = true;
}

void CameraController::orbit(glm::vec2 radians) {
    const glm::vec3 centre = pivot();
    turn(radians);
    current.position = centre - glm::normalize(current.forward) * distance;
}

void CameraController::look(glm::vec2 radians) { turn(radians); }

void CameraController::pan(glm::vec2 pixels, float viewportHeight) {
    const CameraBasis basis = cameraBasis(current);
    // The image's half-height at unit distance along the view is tan(fov / 2) / focal length.
    const float worldPerPixel = 2.0f * distance * tanHalfViewAngle(current) / std::max(viewportHeight, 1.0f);
    current.position -= (basis.right * pixels.x - basis.up * pixels.y) * worldPerPixel;
    hasMoved = true;
}

void CameraController::zoom(float steps) {
    const glm::vec3 centre = pivot();
    distance = std::max(distance * std::pow(0.85f, steps), kMinDistance);
    current.position = centre - glm::normalize(current.forward) * distance;
    hasMoved = true;
}

void CameraController::fly(glm::vec3 move, float seconds) {
    const CameraBasis basis = cameraBasis(current);
    const glm::vec3 step = basis.right * move.x + glm::normalize(current.up) * move.y + glm::normalize(current.forward) * move.z;
    current.position += step * distance * seconds;
    hasMoved = true;
}

std::string sceneCameraLine(const CameraController& controller) {
    Camera camera = controller.camera();
    if (controller.moved()) camera.name += "_free";
    return cameraToJson(camera);
}

float defaultPivotDistance(const Scene& scene, const Camera& camera) {
    glm::vec3 centroid(0.0f);
    for (const SceneObject& object : scene.objects) centroid += object.position;
    if (!scene.objects.empty()) centroid /= static_cast<float>(scene.objects.size());
    const glm::vec3 offset = centroid - camera.position;
    const float ahead = glm::dot(offset, glm::normalize(camera.forward));
    return std::max(ahead > 0.0f ? ahead : glm::length(offset), 0.01f);
}

} // namespace hart
