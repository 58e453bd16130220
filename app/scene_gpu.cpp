#include "scene_gpu.h"

#include <cmath>

#include "object_transform.h"

namespace hart {
namespace {

// Scene-file parameters to the shader's (shaders/sdf_primitives.glsl primitiveDistance).
void packParams(const SceneObject& object, glm::vec4& a, glm::vec4& b) {
    float packed[8] = {};
    for (std::size_t i = 0; i < object.params.size() && i < 8; ++i) packed[i] = object.params[i];
    if (object.type == PrimitiveType::Cone) {
        // The shader takes (sin, cos) of the half angle: no trigonometry per evaluation.
        const float angle = glm::radians(object.params[0]);
        packed[0] = std::sin(angle);
        packed[1] = std::cos(angle);
        packed[2] = object.params[1];
    }
    a = glm::vec4(packed[0], packed[1], packed[2], packed[3]);
    b = glm::vec4(packed[4], packed[5], packed[6], packed[7]);
}

} // namespace

gpu::GpuObject packObject(const SceneObject& object) {
    // world -> object: p_obj = R^T (p - t) / s
    const glm::mat3 toObject = glm::transpose(objectRotation(object.rotationDegrees)) / object.scale;
    const glm::vec3 offset = -(toObject * object.position);
    gpu::GpuObject g{};
    // glm is column-major: toObject[c][r]; rows are what the shader dots with p.
    g.worldToObject0 = glm::vec4(toObject[0][0], toObject[1][0], toObject[2][0], offset.x);
    g.worldToObject1 = glm::vec4(toObject[0][1], toObject[1][1], toObject[2][1], offset.y);
    g.worldToObject2 = glm::vec4(toObject[0][2], toObject[1][2], toObject[2][2], offset.z);
    packParams(object, g.params0, g.params1);
    g.color = glm::vec4(object.color, object.scale);
    g.info = glm::uvec4(static_cast<std::uint32_t>(object.type), 0u, 0u, 0u);
    return g;
}

std::vector<gpu::GpuObject> packObjects(const Scene& scene) {
    std::vector<gpu::GpuObject> out;
    out.reserve(scene.objects.size());
    for (const SceneObject& object : scene.objects) out.push_back(packObject(object));
    return out;
}

} // namespace hart
