// The scene distance: the minimum over every object, each evaluated in its own frame.
// Stage-agnostic (no fragment built-ins) so a compute entry point can include it too.
#ifndef HART_SCENE_DISTANCE_GLSL
#define HART_SCENE_DISTANCE_GLSL

#include "affine.glsl"
#include "csg_eval.glsl"
#include "scene_storage.glsl"

// The scene's object count when it has at most kSmallSceneObjectsMax objects, else 0 (then
// frame.sizes.z says). Why it matters: lavapipe loads a storage buffer with one scalar load only
// where the index is a constant or a push constant; an index that merely is the same in every lane
// (a loop counter) costs a load per lane and per float, about 7 ms per object per 600x600 frame
// for one object's bounds. With the count known, the loops over objects unroll to constant indices.
layout(constant_id = kSpecSmallObjectCount) const uint kSmallObjectCount = 0u;

// The loops' trip count: the constant where the scene is small.
uint sceneObjectCount(uint objectCount) { return kSmallObjectCount > 0u ? kSmallObjectCount : objectCount; }

// Object i as a constant where the scene has one object (its only index is 0).
uint sceneObjectIndex(uint i) { return kSmallObjectCount == 1u ? 0u : i; }

// Evaluations since the start of the invocation, for the cost counters (dead code, and
// removed by the compiler, in pipeline variants that do not record costs).
uint g_sdfEvals = 0u;
uint g_sdfWork = 0u; // the same evaluations weighted by their cost (GpuObject.info.z)
uint g_boundEvals = 0u;

vec3 toObjectSpace(uint i, vec3 p) { return affineRows(sceneObject(i, worldToObject0), sceneObject(i, worldToObject1), sceneObject(i, worldToObject2), p); }

// Distance to object i's early-out bound, in object space.
float boundDistance(uint i, uint kind, vec3 p) {
    if (kind == kBoundSphere) return length(p - sceneObject(i, boundSphere).xyz) - sceneObject(i, boundSphere).w;
    return sdBox(p - sceneObject(i, boundBoxCentre).xyz, sceneObject(i, boundBoxHalf).xyz);
}

// The pruning grid object i's distance reads (objectSdfGrid; CsgGrid says who reads it when).
CsgGrid objectGrid(uint i) { return objectSdfGrid(sceneObject(i, info).x, sceneObject(i, params0)); }

// The object's own SDF, no early out, its grid given. The uniform scale takes it back to world units.
float exactObjectDistanceIn(uint i, vec3 p, CsgGrid grid) {
    return objectSdfIn(sceneObject(i, info).x, toObjectSpace(i, p), sceneObject(i, params0), sceneObject(i, params1), grid) * sceneObject(i, color).w;
}

float exactObjectDistance(uint i, vec3 p) { return exactObjectDistanceIn(i, p, objectGrid(i)); }

// Counts one evaluation of object i's SDF at q (object space): its primitive evaluations (a
// group's leaves, its cell program's inside its pruning grid) and their cost.
void countObjectEvaluation(uint i, vec3 q) {
    uvec2 e = objectEvaluationsAt(sceneObject(i, info).x, q, sceneObject(i, params0), sceneObject(i, info).wz);
    g_sdfEvals += e.x;
    g_sdfWork += e.y;
}

// The object's colour at p: its own, or for a group the blend of its leaves' there.
vec3 objectColor(uint i, vec3 p) {
    if (scenePrimitiveType(kPrimCsg) && sceneObject(i, info).x == kPrimCsg) {
        vec3 q = toObjectSpace(i, p);
        return csgColor(csgColorProgramAt(sceneObject(i, params0), sceneObject(i, params1), q), q);
    }
    return sceneObject(i, color).rgb;
}

// The paper's early out: while p is at least boundThreshold outside the object's bound, the
// bound's distance (a lower bound of the object's, since the bound holds the whole surface)
// stands in for the object's; otherwise the object's own SDF.
float objectDistance(uint i, vec3 p, float boundThreshold) {
    vec3 q = toObjectSpace(i, p);
    float scale = sceneObject(i, color).w;
    uint kind = sceneObject(i, info).y;
    if (kind != kBoundNone) {
        g_boundEvals += 1u;
        float b = boundDistance(i, kind, q) * scale;
        if (b >= boundThreshold) return b;
    }
    countObjectEvaluation(i, q);
    return objectSdf(sceneObject(i, info).x, q, sceneObject(i, params0), sceneObject(i, params1)) * scale;
}

float sceneDistance(vec3 p, uint objectCount, float boundThreshold) {
    float d = 1e30;
    for (uint i = 0u; i < sceneObjectCount(objectCount); ++i) d = min(d, objectDistance(i, p, boundThreshold));
    return d;
}

// The object nearest to p: run once per hit pixel, for its colour, outside the march loop.
uint closestObject(vec3 p, uint objectCount) {
    uint best = 0u;
    float bestDistance = 1e30;
    for (uint i = 0u; i < sceneObjectCount(objectCount); ++i) {
        float d = exactObjectDistance(i, p);
        if (d < bestDistance) { bestDistance = d; best = i; }
    }
    return best;
}

#endif
