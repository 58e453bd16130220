// Where a ray is inside a bounding volume: analytic ray-sphere and ray-box (slab) intervals.
// A ray is o + t * d for any d (object-space directions are not unit: |d| = 1 / scale), so the
// intervals come back in the caller's t. An empty interval has x > y.
#ifndef HART_RAY_INTERVAL_GLSL
#define HART_RAY_INTERVAL_GLSL

const vec2 kEmptyInterval = vec2(1e30, -1e30);

vec2 raySphereInterval(vec3 o, vec3 d, vec3 centre, float radius) {
    vec3 oc = o - centre;
    float a = dot(d, d);
    float b = dot(oc, d);
    float c = dot(oc, oc) - radius * radius;
    float discriminant = b * b - a * c;
    if (discriminant < 0.0) return kEmptyInterval;
    float s = sqrt(discriminant);
    return vec2((-b - s) / a, (-b + s) / a);
}

// Whether the ray o + t d, d of unit length, passes within radius of centre for some t in
// [tMin, tMax]. The miss distance comes from the offset's part across the ray (no b^2 - a c, which
// loses the answer to cancellation when the sphere is small and far), so its rounding is a few
// ulps of the distance to the centre: a caller's slack of 1e-5 of that covers it.
bool rayPassesSphere(vec3 o, vec3 d, vec3 centre, float radius, float tMin, float tMax) {
    vec3 offset = centre - o;
    float along = dot(offset, d);
    vec3 across = offset - along * d;
    float h2 = radius * radius - dot(across, across);
    if (h2 < 0.0) return false;
    float h = sqrt(h2);
    return along + h >= tMin && along - h <= tMax;
}

// invD: 1 / d per component, with zero components replaced by a tiny number of either sign so
// the slabs stay finite (safeInverse).
vec2 rayBoxInterval(vec3 o, vec3 invD, vec3 boxMin, vec3 boxMax) {
    vec3 t0 = (boxMin - o) * invD;
    vec3 t1 = (boxMax - o) * invD;
    vec3 tNear = min(t0, t1), tFar = max(t0, t1);
    return vec2(max(max(tNear.x, tNear.y), tNear.z), min(min(tFar.x, tFar.y), tFar.z));
}

vec3 safeInverse(vec3 d) {
    const float tiny = 1e-20;
    return 1.0 / mix(d, vec3(tiny), lessThan(abs(d), vec3(tiny)));
}

#endif
