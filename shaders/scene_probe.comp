#version 460
#extension GL_GOOGLE_include_directive : require
#ifdef HART_SPLIT_STORAGE
#extension GL_EXT_nonuniform_qualifier : require
#endif
// The scene probe: the scene distance exactly as the march queries it (brute force or either
// BVH traversal, by specialization constant), at points the host chooses. BVH tests compare
// traversals on the device with the real shader code instead of a CPU re-implementation.

#include "gpu_types.h"
#include "scene_query.glsl"

layout(local_size_x = 64) in;

layout(push_constant) uniform SceneProbePush { SceneProbeParams probe; };
layout(std430, set = 0, binding = kBindingScenePoints) readonly buffer PointBuffer { vec4 points[]; };
layout(std430, set = 0, binding = kBindingSceneDistances) writeonly buffer DistanceBuffer { float distances[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= probe.counts.x) return;
    distances[i] = sceneQuery(points[i].xyz, probe.counts.y, probe.march.z);
}
