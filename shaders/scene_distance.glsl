// The scene distance: the minimum over every object, each evaluated in its own frame.
// Stage-agnostic (no fragment built-ins) so a compute entry point can include it too.
#ifndef HART_SCENE_DISTANCE_GLSL
#define HART_SCENE_DISTANCE_GLSL

#include "affine.glsl"
#include "csg_eval.glsl"
#include "scene_storage.glsl"

// The loops' trip count: the constant where the scene is small.
uint sceneObjectCount(uint objectCount) { return kSmallObjectCount > 0u ? kSmallObjectCount : objectCount; }

// Object i as a constant where the scene has one object (its only index is 0).
uint sceneObjectIndex(uint i) { return kSmallObjectCount == 1u ? 0u : i; }

// Evaluations since the start of the invocation, for the cost counters (dead code, and
// removed by the compiler, in pipeline variants that do not record costs).
uint g_sdfEvals = 0u;
uint g_sdfWork = 0u; // the same evaluations weighted by their cost (objectCost)
uint g_boundEvals = 0u;

vec3 toObjectSpace(uint i, vec3 p) { return affineRows(sceneObject(i, worldToObject0), sceneObject(i, worldToObject1), sceneObject(i, worldToObject2), p); }

// Distance to object i's early-out bound, in object space.
float boundDistance(uint i, uint kind, vec3 p) {
    if (kind == kBoundSphere) {
        vec4 sphere = objectBoundSphere(i);
        return length(p - sphere.xyz) - sphere.w;
    }
    return sdBox(p - objectBoundBoxCentre(i), objectBoundBoxHalf(i));
}

// The pruning grid object i's distance reads (objectSdfGrid; CsgGrid says who reads it when).
CsgGrid objectGrid(uint i) { return objectSdfGrid(objectType(i), objectParams0(i)); }

// The object's own SDF, no early out, its grid given. The uniform scale takes it back to world units.
float exactObjectDistanceIn(uint i, vec3 p, CsgGrid grid) {
    return objectSdfIn(objectType(i), toObjectSpace(i, p), objectParams0(i), objectParams1(i), grid) * objectScale(i);
}

float exactObjectDistance(uint i, vec3 p) { return exactObjectDistanceIn(i, p, objectGrid(i)); }

// Counts one evaluation of object i's SDF at q (object space): its primitive evaluations (a
// group's leaves, its cell program's inside its pruning grid) and their cost.
void countObjectEvaluation(uint i, vec3 q) {
    uvec2 e = objectEvaluationsAt(objectType(i), q, objectParams0(i), uvec2(objectEvaluations(i), objectCost(i)));
    g_sdfEvals += e.x;
    g_sdfWork += e.y;
}

// The object's colour at p: its own, or for a group the blend of its leaves' there.
vec3 objectColor(uint i, vec3 p) {
    if (scenePrimitiveType(kPrimCsg) && objectType(i) == kPrimCsg) {
        vec3 q = toObjectSpace(i, p);
        return csgColor(csgColorProgramAt(objectParams0(i), objectParams1(i), q), q);
    }
    return objectOwnColor(i);
}

// The paper's early out: while p is at least boundThreshold outside the object's bound, the
// bound's distance (a lower bound of the object's, since the bound holds the whole surface)
// stands in for the object's; otherwise the object's own SDF.
float objectDistance(uint i, vec3 p, float boundThreshold) {
    vec3 q = toObjectSpace(i, p);
    float scale = objectScale(i);
    uint kind = objectBoundKind(i);
    if (kind != kBoundNone) {
        g_boundEvals += 1u;
        float b = boundDistance(i, kind, q) * scale;
        if (b >= boundThreshold) return b;
    }
    countObjectEvaluation(i, q);
    return objectSdf(objectType(i), q, objectParams0(i), objectParams1(i)) * scale;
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
