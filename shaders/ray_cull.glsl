// Ray-versus-bound culling: before marching, the ray is intersected analytically with
// every bound it can reach - through the BVH when there is one, node by node, nearest first - and
// keeps each object's interval [enter, exit] of t in which it can be hit. The march starts at the
// first entry, evaluates at each step only the objects whose interval holds t, jumps across gaps
// to the next entry, drops an object as soon as its SDF proves the ray leaves its bound before
// reaching it, and ends after the last exit. A ray that misses every bound evaluates no SDF.
// With a BVH the tree is opened lazily, front to back, only as far as the ray has got, so a ray
// that hits early never visits the nodes behind the hit. The list is bounded (kRayCullListSize):
// where more objects reach one t than it holds, that step falls back to the full scene distance.
#ifndef HART_RAY_CULL_GLSL
#define HART_RAY_CULL_GLSL

#include "bvh_traversal.glsl"
#include "ray_interval.glsl"

const float kNoEntry = 1e30;

// The objects the ray is known to reach, unordered. Each keeps the t up to which the ray is
// proven clear of it (its entry until first evaluated, then t + its distance at the last
// evaluation) and its exit; it is done once that clear point passes its exit.
uint g_cullObject[kRayCullListSize];
float g_cullClear[kRayCullListSize];
float g_cullExit[kRayCullListSize];
uint g_cullCount = 0u;

// The BVH nodes not yet opened, each with the t at which the ray enters it. Every object not yet
// in the list lies in one of them, so the list holds every object entered before the smallest
// of those t (the horizon).
uint g_cullStack[kBvhMaxDepth + 1u];
float g_cullStackEnter[kBvhMaxDepth + 1u];
uint g_cullTop = 0u;

// What objectInterval reads of an object: its transform, scale and both object-space bounds.
struct ObjectBounds {
    vec4 worldToObject0, worldToObject1, worldToObject2;
    vec4 sphere;
    vec4 boxCentre, boxHalf;
    float scale;
};

// p in the object's frame (toObjectSpace, from loaded bounds).
vec3 boundsToObjectSpace(ObjectBounds b, vec3 p) { return affineRows(b.worldToObject0, b.worldToObject1, b.worldToObject2, p); }

ObjectBounds loadObjectBounds(uint i) {
    return ObjectBounds(sceneObject(i, worldToObject0), sceneObject(i, worldToObject1), sceneObject(i, worldToObject2), objectBoundSphere(i),
                        vec4(objectBoundBoxCentre(i), 0.0), vec4(objectBoundBoxHalf(i), 0.0), objectScale(i));
}

// The object's interval along the ray, both of its bounds intersected, each grown by pad (world
// units) so that a ray passing within the hit epsilon of the surface still reaches it.
// direction: unit (camera rays are normalized).
vec2 boundsInterval(ObjectBounds b, vec3 origin, vec3 direction, float pad) {
    g_boundEvals += 1u;
    vec3 o = boundsToObjectSpace(b, origin);
    float objectPad = pad / b.scale;
    // The sphere's miss test before the ray is taken into the object's frame: the rows are
    // R^T / scale, so the object-space direction d = W direction has |d|^2 = 1 / scale^2, and
    // dot(oc, d) = dot(W^T oc, direction), where W^T oc is the same for every ray from this
    // origin. That leaves one dot product per ray. Its rounding differs from the test below by a
    // few ulps of |oc|^2 / scale^2, so it rejects only a discriminant below -1e-4 of that: the
    // test below would reject it too, and every interval stays as it was.
    vec3 oc = o - b.sphere.xyz;
    float radius = b.sphere.w + objectPad;
    float invScale2 = 1.0 / (b.scale * b.scale);
    vec3 ocWorld = oc.x * b.worldToObject0.xyz + oc.y * b.worldToObject1.xyz + oc.z * b.worldToObject2.xyz;
    float along = dot(ocWorld, direction);
    float ocLength2 = dot(oc, oc);
    if (along * along - invScale2 * (ocLength2 - radius * radius) < -1e-4 * invScale2 * ocLength2) return kEmptyInterval;
    vec3 d = vec3(dot(b.worldToObject0.xyz, direction), dot(b.worldToObject1.xyz, direction), dot(b.worldToObject2.xyz, direction));
    vec2 s = raySphereInterval(o, d, b.sphere.xyz, radius);
    // A ray that misses the sphere misses the interval whatever the box says, and every caller
    // only tests an interval for emptiness: the box's slabs and three divisions are skipped
    // where a whole SIMD group misses the sphere (most of the screen, around a small object).
    if (s.x > s.y) return s;
    vec3 centre = b.boxCentre.xyz, halfExtent = b.boxHalf.xyz + objectPad;
    vec2 box = rayBoxInterval(o, safeInverse(d), centre - halfExtent, centre + halfExtent);
    return vec2(max(s.x, box.x), min(s.y, box.y));
}

vec2 objectInterval(uint i, vec3 origin, vec3 direction, float pad) {
    return boundsInterval(loadObjectBounds(i), origin, direction, pad);
}

bool candidateLive(uint j) { return g_cullClear[j] <= g_cullExit[j]; }

void appendCandidate(uint object, float enter, float exit) {
    g_cullObject[g_cullCount] = object;
    g_cullClear[g_cullCount] = enter;
    g_cullExit[g_cullCount] = exit;
    g_cullCount += 1u;
}

void removeDoneCandidates() {
    uint kept = 0u;
    for (uint j = 0u; j < g_cullCount; ++j) {
        if (!candidateLive(j)) continue;
        g_cullObject[kept] = g_cullObject[j];
        g_cullClear[kept] = g_cullClear[j];
        g_cullExit[kept] = g_cullExit[j];
        ++kept;
    }
    g_cullCount = kept;
}

// Takes object i, its interval span, as a candidate from t on. When more reach the ray than the
// list holds, the nearest entries are kept and horizon becomes the first entry left out.
void considerCandidate(uint i, vec2 span, float t, float tMax, inout float horizon) {
    float enter = max(span.x, t);
    if (enter > min(span.y, tMax)) return;
    if (g_cullCount < kRayCullListSize) {
        appendCandidate(i, enter, span.y);
        return;
    }
    uint farthest = 0u;
    for (uint j = 1u; j < kRayCullListSize; ++j) {
        if (g_cullClear[j] > g_cullClear[farthest]) farthest = j;
    }
    if (enter >= g_cullClear[farthest]) {
        horizon = min(horizon, enter);
        return;
    }
    horizon = min(horizon, g_cullClear[farthest]);
    g_cullObject[farthest] = i;
    g_cullClear[farthest] = enter;
    g_cullExit[farthest] = span.y;
}

// Without a BVH: every object's interval from t on. Returns the horizon.
float gatherAllObjects(vec3 origin, vec3 direction, float t, float tMax, uint objectCount, float pad) {
    g_cullCount = 0u;
    float horizon = kNoEntry;
    if (kSmallObjectCount > 0u) {
        // Constant indices (see kSmallObjectCount): the bound tests' loads are scalar.
        [[unroll]] for (uint i = 0u; i < kSmallSceneObjectsMax; ++i) {
            if (i < kSmallObjectCount) considerCandidate(i, objectInterval(i, origin, direction, pad), t, tMax, horizon);
        }
        return horizon;
    }
    for (uint i = 0u; i < objectCount; ++i) considerCandidate(i, objectInterval(i, origin, direction, pad), t, tMax, horizon);
    return horizon;
}

// Node bounds hold the objects' world boxes, which hold their rotated, grown object-space bounds
// only when grown by up to sqrt(3) pad: nodes are grown by 2 pad.
void pushNodeIfReached(uint n, vec3 origin, vec3 direction, vec3 invDirection, float t, float tMax, float pad) {
    g_nodesVisited += 1u;
    float nodePad = 2.0 * pad;
    vec2 span = kBvhKind == kBvhSphere
        ? raySphereInterval(origin, direction, bvhNode(n, boundA).xyz, bvhNode(n, boundA).w + nodePad)
        : rayBoxInterval(origin, invDirection, bvhNode(n, boundA).xyz - nodePad, bvhNode(n, boundB).xyz + nodePad);
    float enter = max(span.x, t);
    if (enter > min(span.y, tMax)) return;
    g_cullStack[g_cullTop] = n;
    g_cullStackEnter[g_cullTop] = enter;
    g_cullTop += 1u;
}

float stackHorizon() {
    float h = kNoEntry;
    for (uint k = 0u; k < g_cullTop; ++k) h = min(h, g_cullStackEnter[k]);
    return h;
}

// Opens BVH nodes, nearest child on top, until the horizon is past t; where the list is empty,
// t moves straight on to the horizon (nothing lies before it). Returns the horizon, at or before
// t only when the list is too full to take the next leaf.
float openNodesUpTo(inout float t, vec3 origin, vec3 direction, float tMax, float pad) {
    removeDoneCandidates();
    vec3 invDirection = safeInverse(direction);
    while (g_cullTop > 0u) {
        // The top is usually the nearest node; the whole stack is scanned only when it is past t.
        if (g_cullStackEnter[g_cullTop - 1u] > t) {
            float horizon = stackHorizon();
            if (horizon > t) {
                if (g_cullCount > 0u || horizon > tMax) return horizon;
                t = horizon;
            }
        }
        uint n = g_cullStack[g_cullTop - 1u];
        uint count = bvhNode(n, link).y;
        if (count > 0u) {
            if (g_cullCount + count > kRayCullListSize) return stackHorizon();
            g_cullTop -= 1u;
            uint first = bvhNode(n, link).x;
            for (uint i = first; i < first + count; ++i) {
                vec2 span = objectInterval(i, origin, direction, pad);
                float enter = max(span.x, t);
                if (enter <= min(span.y, tMax)) appendCandidate(i, enter, span.y);
            }
            continue;
        }
        g_cullTop -= 1u;
        uint left = n + 1u, right = bvhNode(n, link).x;
        // Far child first, so the near one is opened next: the order only affects speed.
        uint before = g_cullTop;
        pushNodeIfReached(left, origin, direction, invDirection, t, tMax, pad);
        pushNodeIfReached(right, origin, direction, invDirection, t, tMax, pad);
        if (g_cullTop == before + 2u && g_cullStackEnter[before] < g_cullStackEnter[before + 1u]) {
            uint node = g_cullStack[before];
            float enter = g_cullStackEnter[before];
            g_cullStack[before] = g_cullStack[before + 1u];
            g_cullStackEnter[before] = g_cullStackEnter[before + 1u];
            g_cullStack[before + 1u] = node;
            g_cullStackEnter[before + 1u] = enter;
        }
    }
    return kNoEntry;
}

// The full scene distance, for a step where the list cannot hold every object around t.
float fullSceneDistance(vec3 p, uint objectCount, float boundThreshold, bool throughBvh) {
    if (throughBvh) return bvhDistanceBranchAndBound(p, boundThreshold, false);
    return sceneDistance(p, objectCount, boundThreshold);
}

// marchCulled of a scene of one object without a BVH (kSmallObjectCount 1): the list would
// hold that object alone, so its clear point and exit are two floats, with no list and no loop
// over it. The same steps, t and result as the list's march below, step for step: a first
// step that only reaches the interval's entry, an evaluation where the clear point is reached,
// and the end where it passes the exit. A group's grid header is read once (objectGrid), not
// at every step.
MarchResult marchCulledOneObject(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps) {
    vec2 span = objectInterval(0u, origin, direction, hitEpsilon);
    float clear = max(span.x, 0.0), exit = span.y;
    if (clear > min(exit, maxDistance)) return MarchResult(0.0, 0u, 0u, kNoObject);
    CsgGrid grid = objectGrid(0u);
    float t = 0.0;
    uint steps = 0u;
    while (steps < maxSteps) {
        if (t > maxDistance) return MarchResult(t, steps, 0u, kNoObject);
        ++steps;
        if (clear <= t) {
            vec3 p = origin + t * direction;
            countObjectEvaluation(0u, toObjectSpace(0u, p));
            float d = exactObjectDistanceIn(0u, p, grid);
            if (d < hitEpsilon) return MarchResult(t, steps, kCostHit, 0u);
            if (isnan(d) || isinf(d)) return MarchResult(t, steps, kCostNonFinite, kNoObject);
            clear = t + d;
            if (clear > exit) return MarchResult(t, steps, 0u, kNoObject);
        }
        if (clear >= kNoEntry) return MarchResult(t, steps, 0u, kNoObject);
        t = clear;
    }
    return MarchResult(t, maxSteps, kCostStepLimit, kNoObject);
}

// The march of march.glsl with culling: the same hit test (an object's distance below the hit
// epsilon) and step limit. Each step evaluates only the objects whose clear point the ray has
// reached, and moves to the nearest clear point or the horizon, whichever comes first: each
// object is stepped by its own distance, not by the minimum over all of them.
MarchResult marchCulled(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps, uint objectCount,
                        float boundThreshold, bool throughBvh) {
    if (kSmallObjectCount == 1u && !throughBvh) return marchCulledOneObject(origin, direction, hitEpsilon, maxDistance, maxSteps);
    float t = 0.0;
    float horizon;
    g_cullCount = 0u;
    if (throughBvh) {
        g_cullTop = 0u;
        pushNodeIfReached(0u, origin, direction, safeInverse(direction), t, maxDistance, hitEpsilon);
        horizon = stackHorizon();
    } else {
        horizon = gatherAllObjects(origin, direction, t, maxDistance, objectCount, hitEpsilon);
    }
    uint steps = 0u;
    while (steps < maxSteps) {
        if (horizon <= t) {
            horizon = throughBvh ? openNodesUpTo(t, origin, direction, maxDistance, hitEpsilon)
                                 : gatherAllObjects(origin, direction, t, maxDistance, objectCount, hitEpsilon);
        }
        if (t > maxDistance || (g_cullCount == 0u && horizon >= kNoEntry)) return MarchResult(t, steps, 0u, kNoObject);
        ++steps;
        vec3 p = origin + t * direction;
        if (horizon <= t) {
            // More objects reach t than the list holds: one step by the full scene distance.
            float d = fullSceneDistance(p, objectCount, boundThreshold, throughBvh);
            // The object hit is left to tracePixel's sceneClosestObject, the one place that inlines it.
            if (d < hitEpsilon) return MarchResult(t, steps, kCostHit, kNoObject);
            if (isnan(d) || isinf(d)) return MarchResult(t, steps, kCostNonFinite, kNoObject);
            t += d;
            continue;
        }
        float next = horizon;
        for (uint j = 0u; j < g_cullCount; ++j) {
            if (!candidateLive(j)) continue;
            if (g_cullClear[j] <= t) {
                uint object = sceneObjectIndex(g_cullObject[j]);
                countObjectEvaluation(object, toObjectSpace(object, p));
                float d = exactObjectDistance(object, p);
                if (d < hitEpsilon) return MarchResult(t, steps, kCostHit, object);
                if (isnan(d) || isinf(d)) return MarchResult(t, steps, kCostNonFinite, kNoObject);
                // Past its exit the ray cannot reach it any more: done with it.
                g_cullClear[j] = t + d;
                if (!candidateLive(j)) continue;
            }
            next = min(next, g_cullClear[j]);
        }
        if (next >= kNoEntry) return MarchResult(t, steps, 0u, kNoObject);
        t = next;
    }
    return MarchResult(t, maxSteps, kCostStepLimit, kNoObject);
}

#endif
