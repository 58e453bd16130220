// The scene distance: the minimum over every object, each evaluated in its own frame.
// Stage-agnostic (no fragment built-ins) so a compute entry point can include it too.
#ifndef HART_SCENE_DISTANCE_GLSL
#define HART_SCENE_DISTANCE_GLSL

#include "sdf_primitives.glsl"

layout(std430, set = 0, binding = kBindingObjects) readonly buffer ObjectBuffer { GpuObject objects[]; };

// Primitive evaluations since the start of the invocation, for the cost counters.
uint g_sdfEvals = 0u;

vec3 toObjectSpace(uint i, vec3 p) {
    return vec3(dot(objects[i].worldToObject0.xyz, p) + objects[i].worldToObject0.w,
                dot(objects[i].worldToObject1.xyz, p) + objects[i].worldToObject1.w,
                dot(objects[i].worldToObject2.xyz, p) + objects[i].worldToObject2.w);
}

float objectDistance(uint i, vec3 p) {
    float d = primitiveDistance(objects[i].info.x, toObjectSpace(i, p), objects[i].params0, objects[i].params1);
    return d * objects[i].color.w; // uniform scale: object-space distance back to world units
}

float sceneDistance(vec3 p, uint objectCount) {
    float d = 1e30;
    for (uint i = 0u; i < objectCount; ++i) d = min(d, objectDistance(i, p));
    g_sdfEvals += objectCount;
    return d;
}

// The object nearest to p: run once per hit pixel, for its colour, outside the march loop.
uint closestObject(vec3 p, uint objectCount) {
    uint best = 0u;
    float bestDistance = 1e30;
    for (uint i = 0u; i < objectCount; ++i) {
        float d = objectDistance(i, p);
        if (d < bestDistance) { bestDistance = d; best = i; }
    }
    return best;
}

#endif
