// The tiled path's march (trace.comp): a ray traces the objects of its 4x4 patch's list
// (tile_lists.comp) one object at a time, in list order, and keeps the nearest hit, instead of
// gathering them into a candidate list and marching their union (marchCulled, ray_cull.glsl).
//
// Why: neighbouring rays of a scene of pixel-sized objects hit, graze and miss different objects,
// so in the union march the lanes of a SIMD group evaluate different objects at every step: each
// lane loads its own object's transform and parameters (per-lane gathers on lavapipe) and the
// group runs several primitives' code. Here every lane of a subgroup that shares a list marches
// the same object at the same time: its data is loaded once per subgroup and broadcast, and its
// SDF is the one branch the group takes. Measured in docs/scaling-history.md ("The list march").
//
// The same hits as the union march: that march evaluates each candidate at the points of its own
// sequence (its entry, then t + its own distance) and stops at the first point, in t, where one
// is hit. Marching each object alone from its entry gives the same points, so the nearest hit
// over the objects is the union march's hit, at the same t and object; an object listed later
// takes over only at a smaller t (the union march, at a tie, evaluates the earlier candidate
// first). What differs is the work: an object marched before a nearer hit is found may be
// evaluated past that hit, which the union march never does, and there is no candidate-list
// limit (kRayCullListSize) and so no full-scene fallback step. A ray that may have reached the
// step limit (which the union march counts in its passes, in t order) is marched again by the
// union march (marchFromTileList), so the limit ends rays as it always did.
#ifndef HART_LIST_MARCH_GLSL
#define HART_LIST_MARCH_GLSL

#include "ray_cull.glsl"

// The list the pixel being traced reads (trace.comp's useTileList). tileListObject(k) is its k-th
// object, tileListSphere(k) that object's world bounding sphere grown by more than the pad its
// bounds are grown by here, plus rounding slack (tile_lists.comp).
uint g_tileList = 0u;
bool g_useTileList = false;
uint g_tileListCount = 0u;
uint tileListObject(uint k);
vec4 tileListSphere(uint k);

// What marching one listed object reads of it.
struct ListedObject {
    ObjectBounds bounds; // for the ray's interval, and its transform and scale for the SDF
    vec4 params0;        // objectParams0
    vec4 params1;        // objectParams1
    uint type;           // objectType
    uint cost;           // objectCost, for the sdfWork counter
    uint evaluations;    // objectEvaluations, for the sdfEvals counter
    uint index;
};

ListedObject loadListedObject(uint i) {
    return ListedObject(loadObjectBounds(i), objectParams0(i), objectParams1(i), objectType(i), objectCost(i), objectEvaluations(i), i);
}

ListedObject broadcastListedObject(ListedObject o, uint lane) {
    ObjectBounds b = o.bounds;
    return ListedObject(ObjectBounds(subgroupBroadcast(b.worldToObject0, lane), subgroupBroadcast(b.worldToObject1, lane),
                                     subgroupBroadcast(b.worldToObject2, lane), subgroupBroadcast(b.sphere, lane),
                                     subgroupBroadcast(b.boxCentre, lane), subgroupBroadcast(b.boxHalf, lane),
                                     subgroupBroadcast(b.scale, lane)),
                        subgroupBroadcast(o.params0, lane), subgroupBroadcast(o.params1, lane), subgroupBroadcast(o.type, lane),
                        subgroupBroadcast(o.cost, lane), subgroupBroadcast(o.evaluations, lane), subgroupBroadcast(o.index, lane));
}

// The ray's march so far.
struct ListMarch {
    float end;        // where marching stops: maxDistance (inclusive) until found, then the hit's t (exclusive)
    bool found;       // a hit or a non-finite distance ended the ray at end
    uint flags;       // kCostHit or kCostNonFinite once found
    uint object;      // the object hit
    uint evaluations; // SDF evaluations, all objects together
    float firstEntry; // the nearest entry into a reached object's interval
};

// Whether an object's listed sphere can hold a point the march still evaluates. Its events lie
// within its bounds, which the sphere holds, so a sphere wholly past the end cannot.
bool listedSphereReached(vec4 sphere, vec3 origin, vec3 direction, ListMarch m) {
    g_boundEvals += 1u;
    return rayPassesSphere(origin, direction, sphere.xyz, sphere.w, 0.0, m.end);
}

// Marches the ray through one object's interval (both bounds, grown by the hit epsilon, as the
// union march's candidates), from its entry until it hits, leaves the interval or reaches the end:
// maxDistance (inclusive, as the union march's miss test) until a hit, then the hit's t
// (exclusive: at a tie the earlier object keeps the hit).
void marchListedObject(ListedObject o, vec3 origin, vec3 direction, float hitEpsilon, uint maxSteps, inout ListMarch m) {
    vec2 span = boundsInterval(o.bounds, origin, direction, hitEpsilon);
    float t = max(span.x, 0.0);
    if (t > min(span.y, m.end)) return;
    m.firstEntry = min(m.firstEntry, t);
    while (t <= span.y && (m.found ? t < m.end : t <= m.end) && m.evaluations < maxSteps) {
        m.evaluations += 1u;
        vec3 p = origin + t * direction;
        vec3 q = boundsToObjectSpace(o.bounds, p);
        uvec2 e = objectEvaluationsAt(o.type, q, o.params0, uvec2(o.evaluations, o.cost));
        g_sdfEvals += e.x;
        g_sdfWork += e.y;
        float d = objectSdf(o.type, q, o.params0, o.params1) * o.bounds.scale;
        // As the union march: a distance below the epsilon (-inf too) is a hit, else NaN or +inf ends the ray.
        bool nonFinite = !(d < hitEpsilon) && (isnan(d) || isinf(d));
        if (d < hitEpsilon || nonFinite) {
            m.end = t;
            m.found = true;
            m.flags = nonFinite ? kCostNonFinite : kCostHit;
            m.object = nonFinite ? kNoObject : o.index;
            return;
        }
        t += d;
    }
}

// When every lane of the subgroup traces a ray of the same patch (8-lane groups on a 4x4 patch,
// trace.comp's pixel order), lane r fetches entry base + r of the list and its object, and the
// group marches each fetched object in turn, broadcast from its fetcher, where some lane's ray
// reaches its sphere: one load per subgroup instead of one per lane (on lavapipe every load a
// lane makes is a gather of its own, a broadcast a register move). Returns false, doing nothing,
// where the lanes do not share one list.
bool marchSharedTileList(vec3 origin, vec3 direction, float hitEpsilon, uint maxSteps, inout ListMarch m) {
    uint lanes = gl_SubgroupSize;
    // A patch is 16 consecutive invocations: wider subgroups always span several lists.
    if (lanes > kTileListPatchSize * kTileListPatchSize) return false;
    if (subgroupBallotBitCount(subgroupBallot(true)) != lanes || !subgroupAllEqual(g_tileList)) return false;
    uint count = g_tileListCount;
    for (uint base = 0u; base < count; base += lanes) {
        uint k = base + gl_SubgroupInvocationID;
        bool fetched = k < count;
        vec4 fetchedSphere = fetched ? tileListSphere(k) : vec4(0.0);
        ListedObject fetchedObject = loadListedObject(fetched ? tileListObject(k) : 0u);
        uint entries = min(lanes, count - base);
        for (uint r = 0u; r < entries; ++r) {
            bool reached = listedSphereReached(subgroupBroadcast(fetchedSphere, r), origin, direction, m);
            if (!subgroupAny(reached)) continue;
            ListedObject o = broadcastListedObject(fetchedObject, r);
            if (reached) marchListedObject(o, origin, direction, hitEpsilon, maxSteps, m);
        }
    }
    return true;
}

// The march of a ray from its patch's list; false where the pixel has none (not the tiled path,
// or its patch's list overflowed), and the caller marches it by ray culling instead. Steps: one
// to reach the first entry where it is ahead of the camera, then one per evaluation (the union
// march's passes merge evaluations at equal t and never count those past the hit, so it takes
// as many or fewer). Where that count reaches the step limit the ray may have run out of steps
// in the union march, which then marches it instead, its counters restored. A miss's t is
// maxDistance (the union march's is its last sample; no shading reads either).
bool marchFromTileList(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps, out MarchResult result) {
    result = MarchResult(0.0, 0u, 0u, kNoObject);
    if (!g_useTileList) return false;
    uint sdfEvals = g_sdfEvals, sdfWork = g_sdfWork, boundEvals = g_boundEvals;
    ListMarch m = ListMarch(maxDistance, false, 0u, kNoObject, 0u, kNoEntry);
    if (!marchSharedTileList(origin, direction, hitEpsilon, maxSteps, m)) {
        for (uint k = 0u; k < g_tileListCount; ++k) {
            if (listedSphereReached(tileListSphere(k), origin, direction, m))
                marchListedObject(loadListedObject(tileListObject(k)), origin, direction, hitEpsilon, maxSteps, m);
        }
    }
    uint steps = m.evaluations + (m.firstEntry > 0.0 && m.firstEntry < kNoEntry ? 1u : 0u);
    if (steps >= maxSteps) {
        g_sdfEvals = sdfEvals;
        g_sdfWork = sdfWork;
        g_boundEvals = boundEvals;
        return false;
    }
    result = MarchResult(m.found ? m.end : maxDistance, steps, m.found ? m.flags : 0u, m.object);
    return true;
}

#endif
