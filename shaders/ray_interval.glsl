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
