#include "accel/scene_gpu.h"

#include <cmath>
#include <stdexcept>

#include "scene/object_transform.h"

namespace hart {
PackedParams packPrimitiveParams(PrimitiveType type, std::span<const float> params) {
    float packed[8] = {};
    for (std::size_t i = 0; i < params.size() && i < 8; ++i) packed[i] = params[i];
    if (type == PrimitiveType::Cone) {
        // The shader takes (sin, cos) of the half angle: no trigonometry per evaluation.
        const float angle = glm::radians(params[0]);
        packed[0] = std::sin(angle);
        packed[1] = std::cos(angle);
        packed[2] = params[1];
    }
    return {glm::vec4(packed[0], packed[1], packed[2], packed[3]), glm::vec4(packed[4], packed[5], packed[6], packed[7])};
}

gpu::GpuObject packObject(const SceneObject& object, const ObjectBound& bound) {
    // world -> object: p_obj = R^T (p - t) / s
    const glm::mat3 toObject = glm::transpose(objectRotation(object.rotationDegrees)) / object.scale;
    const glm::vec3 offset = -(toObject * object.position);
    gpu::GpuObject g{};
    // glm is column-major: toObject[c][r]; rows are what the shader dots with p.
    g.worldToObject0 = glm::vec4(toObject[0][0], toObject[1][0], toObject[2][0], offset.x);
    g.worldToObject1 = glm::vec4(toObject[0][1], toObject[1][1], toObject[2][1], offset.y);
    g.worldToObject2 = glm::vec4(toObject[0][2], toObject[1][2], toObject[2][2], offset.z);
    const PackedParams params = packPrimitiveParams(object.type, object.params);
    g.params0 = params.a;
    g.params1 = params.b;
    g.color = glm::vec4(object.color, object.scale);
    // Both bounds go up whatever the early out: ray culling uses both (an empty bound is all zero).
    g.boundSphere = glm::vec4(bound.sphereCentre, bound.sphereRadius);
    g.boundBoxCentre = glm::vec4(0.5f * (bound.boxMin + bound.boxMax), 0.0f);
    g.boundBoxHalf = glm::vec4(0.5f * (bound.boxMax - bound.boxMin), 0.0f);
    const auto evaluationCost = static_cast<std::uint32_t>(std::lround(primitiveInfo(object.type).evaluationCost * gpu::kEvaluationCostScale));
    g.info = glm::uvec4(static_cast<std::uint32_t>(object.type), static_cast<std::uint32_t>(object.bound), evaluationCost, 0u);
    return g;
}

std::vector<gpu::GpuObject> packObjects(const Scene& scene, std::span<const ObjectBound> bounds) {
    if (bounds.size() != scene.objects.size()) throw std::invalid_argument("packObjects: one bound per object expected");
    std::vector<gpu::GpuObject> out;
    out.reserve(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) out.push_back(packObject(scene.objects[i], bounds[i]));
    return out;
}

} // namespace hart
