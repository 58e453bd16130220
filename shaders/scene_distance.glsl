// The scene distance: the minimum over every object, each evaluated in its own frame.
// Stage-agnostic (no fragment built-ins) so a compute entry point can include it too.
#ifndef HART_SCENE_DISTANCE_GLSL
#define HART_SCENE_DISTANCE_GLSL

#include "sdf_primitives.glsl"

layout(std430, set = 0, binding = kBindingObjects) readonly buffer ObjectBuffer { GpuObject objects[]; };

// Evaluations since the start of the invocation, for the cost counters (dead code, and
// removed by the compiler, in pipeline variants that do not record costs).
uint g_sdfEvals = 0u;
uint g_sdfWork = 0u; // the same evaluations weighted by their cost (GpuObject.info.z)
uint g_boundEvals = 0u;

// p by the affine map whose rows are row0..row2 (xyz: the linear part, w: the translation).
vec3 affineRows(vec4 row0, vec4 row1, vec4 row2, vec3 p) {
    return vec3(dot(row0.xyz, p) + row0.w, dot(row1.xyz, p) + row1.w, dot(row2.xyz, p) + row2.w);
}

vec3 toObjectSpace(uint i, vec3 p) { return affineRows(objects[i].worldToObject0, objects[i].worldToObject1, objects[i].worldToObject2, p); }

// Distance to object i's early-out bound, in object space.
float boundDistance(uint i, uint kind, vec3 p) {
    if (kind == kBoundSphere) return length(p - objects[i].boundSphere.xyz) - objects[i].boundSphere.w;
    return sdBox(p - objects[i].boundBoxCentre.xyz, objects[i].boundBoxHalf.xyz);
}

// The object's own SDF, no early out. The uniform scale takes it back to world units.
float exactObjectDistance(uint i, vec3 p) {
    return primitiveDistance(objects[i].info.x, toObjectSpace(i, p), objects[i].params0, objects[i].params1) * objects[i].color.w;
}

// The paper's early out: while p is at least boundThreshold outside the object's bound, the
// bound's distance (a lower bound of the object's, since the bound holds the whole surface)
// stands in for the object's; otherwise the object's own SDF.
float objectDistance(uint i, vec3 p, float boundThreshold) {
    vec3 q = toObjectSpace(i, p);
    float scale = objects[i].color.w;
    uint kind = objects[i].info.y;
    if (kind != kBoundNone) {
        g_boundEvals += 1u;
        float b = boundDistance(i, kind, q) * scale;
        if (b >= boundThreshold) return b;
    }
    g_sdfEvals += 1u;
    g_sdfWork += objects[i].info.z;
    return primitiveDistance(objects[i].info.x, q, objects[i].params0, objects[i].params1) * scale;
}

float sceneDistance(vec3 p, uint objectCount, float boundThreshold) {
    float d = 1e30;
    for (uint i = 0u; i < objectCount; ++i) d = min(d, objectDistance(i, p, boundThreshold));
    return d;
}

// The object nearest to p: run once per hit pixel, for its colour, outside the march loop.
uint closestObject(vec3 p, uint objectCount) {
    uint best = 0u;
    float bestDistance = 1e30;
    for (uint i = 0u; i < objectCount; ++i) {
        float d = exactObjectDistance(i, p);
        if (d < bestDistance) { bestDistance = d; best = i; }
    }
    return best;
}

#endif
