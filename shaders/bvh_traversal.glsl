// The scene distance through the BVH (the paper's section 6.3), no recursion: an explicit stack.
// Objects are in BVH leaf order, so a leaf's objects are one contiguous range.
#ifndef HART_BVH_TRAVERSAL_GLSL
#define HART_BVH_TRAVERSAL_GLSL

#include "scene_distance.glsl"

layout(constant_id = kSpecBvhKind) const uint kBvhKind = kBvhBox;

// Nodes visited since the start of the invocation, for the cost counters.
uint g_nodesVisited = 0u;

float nodeDistance(uint n, vec3 p) {
    if (kBvhKind == kBvhSphere) return length(p - bvhNode(n, boundA).xyz) - bvhNode(n, boundA).w;
    vec3 centre = 0.5 * (bvhNode(n, boundA).xyz + bvhNode(n, boundB).xyz);
    return sdBox(p - centre, 0.5 * (bvhNode(n, boundB).xyz - bvhNode(n, boundA).xyz));
}

float leafDistance(uint n, vec3 p, float boundThreshold) {
    float d = 1e30;
    uint first = bvhNode(n, link).x;
    uint end = first + bvhNode(n, link).y;
    for (uint i = first; i < end; ++i) d = min(d, objectDistance(i, p, boundThreshold));
    return d;
}

// The paper's semantics: a node the point is at least the threshold outside of answers with its
// own distance; inside it, both children are asked and the minimum taken. No order, no pruning.
float bvhDistancePaper(vec3 p, float boundThreshold) {
    uint stack[kBvhMaxDepth];
    uint top = 0u;
    stack[top++] = 0u;
    float d = 1e30;
    while (top > 0u) {
        uint n = stack[--top];
        g_nodesVisited += 1u;
        float nd = nodeDistance(n, p);
        if (nd >= boundThreshold) {
            d = min(d, nd);
        } else if (bvhNode(n, link).y > 0u) {
            d = min(d, leafDistance(n, p, boundThreshold));
        } else {
            stack[top++] = bvhNode(n, link).x; // right
            stack[top++] = n + 1u;          // left, next in depth-first order
        }
    }
    return d;
}

// Branch and bound: children nearer first, and a node whose bound is no closer than the best
// distance so far is skipped (nothing inside it can be closer: the bound contains its objects).
// interiorEarlyOut (a compile-time constant at each call) picks what a node the point is at
// least the threshold outside of answers:
// - true (the pruned traversal): every node answers with its own distance, as in the paper, so
//   the result is exactly bvhDistancePaper's, from fewer node visits;
// - false (the nearest traversal): only leaves do; interior nodes are opened. Their bounds are
//   big and loose, and answering with them makes the march crawl in tiny steps through big
//   scenes. The result lies between the paper's query and brute force.
// Both equal brute force wherever brute force is within the threshold of a surface.
float bvhDistanceBranchAndBound(vec3 p, float boundThreshold, bool interiorEarlyOut) {
    uint stack[kBvhMaxDepth];
    float stackDistance[kBvhMaxDepth];
    uint top = 0u;
    stack[top] = 0u;
    stackDistance[top++] = nodeDistance(0u, p);
    float best = 1e30;
    while (top > 0u) {
        --top;
        uint n = stack[top];
        float nd = stackDistance[top];
        if (nd >= best) continue;
        g_nodesVisited += 1u;
        bool leaf = bvhNode(n, link).y > 0u;
        if (nd >= boundThreshold && (leaf || interiorEarlyOut)) {
            best = nd;
            continue;
        }
        if (leaf) {
            best = min(best, leafDistance(n, p, boundThreshold));
            continue;
        }
        uint left = n + 1u, right = bvhNode(n, link).x;
        float dl = nodeDistance(left, p), dr = nodeDistance(right, p);
        // Push the farther first so the nearer is popped next.
        bool leftNearer = dl <= dr;
        uint nearChild = leftNearer ? left : right, farChild = leftNearer ? right : left;
        float nearDistance = min(dl, dr), farDistance = max(dl, dr);
        if (farDistance < best) { stack[top] = farChild; stackDistance[top++] = farDistance; }
        if (nearDistance < best) { stack[top] = nearChild; stackDistance[top++] = nearDistance; }
    }
    return best;
}

// The object nearest to p by its exact SDF, through the tree: for the hit pixel's colour.
uint bvhClosestObject(vec3 p) {
    uint stack[kBvhMaxDepth];
    float stackDistance[kBvhMaxDepth];
    uint top = 0u;
    stack[top] = 0u;
    stackDistance[top++] = nodeDistance(0u, p);
    float best = 1e30;
    uint bestObject = 0u;
    while (top > 0u) {
        --top;
        uint n = stack[top];
        if (stackDistance[top] >= best) continue;
        if (bvhNode(n, link).y > 0u) {
            uint first = bvhNode(n, link).x;
            for (uint i = first; i < first + bvhNode(n, link).y; ++i) {
                float d = exactObjectDistance(i, p);
                if (d < best) { best = d; bestObject = i; }
            }
            continue;
        }
        uint left = n + 1u, right = bvhNode(n, link).x;
        float dl = nodeDistance(left, p), dr = nodeDistance(right, p);
        bool leftNearer = dl <= dr;
        if (max(dl, dr) < best) { stack[top] = leftNearer ? right : left; stackDistance[top++] = max(dl, dr); }
        if (min(dl, dr) < best) { stack[top] = leftNearer ? left : right; stackDistance[top++] = min(dl, dr); }
    }
    return bestObject;
}

#endif
