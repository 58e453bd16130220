// The scene distance as the march asks for it: brute force over every object, or through the
// BVH with either traversal, chosen by specialization constant so unused paths never run.
#ifndef HART_SCENE_QUERY_GLSL
#define HART_SCENE_QUERY_GLSL

#include "bvh_traversal.glsl"

layout(constant_id = kSpecTraversal) const uint kTraversal = kTraversalLinear;

float sceneQuery(vec3 p, uint objectCount, float boundThreshold) {
    if (kTraversal == kTraversalPaper) return bvhDistancePaper(p, boundThreshold);
    if (kTraversal == kTraversalPruned) return bvhDistanceBranchAndBound(p, boundThreshold, true);
    if (kTraversal == kTraversalNearest) return bvhDistanceBranchAndBound(p, boundThreshold, false);
    return sceneDistance(p, objectCount, boundThreshold);
}

// The object nearest to a hit that the march did not name: through the BVH where there is one.
uint sceneClosestObject(vec3 p, uint objectCount) {
    if (kTraversal == kTraversalLinear || kBvhKind == kBvhNone) return closestObject(p, objectCount);
    return bvhClosestObject(p);
}

#endif
