// Sphere tracing with the paper's semantics. Stage-agnostic (no fragment built-ins).
#ifndef HART_MARCH_GLSL
#define HART_MARCH_GLSL

#include "scene_query.glsl"

struct MarchResult {
    float t;        // distance along the ray of the last sample
    uint steps;     // scene-distance evaluations made
    uint flags;     // kCostHit, kCostStepLimit, kCostNonFinite
    uint object;    // the object hit when the march knows it, else kNoObject
};

// Steps t by the scene distance; a hit when that distance is below the hit epsilon, a miss when
// t passes maxDistance or the steps run out. A NaN or infinite distance ends the ray as a miss
// (flagged) instead of marching a NaN t until maxSteps.
MarchResult march(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps, uint objectCount,
                  float boundThreshold) {
    float t = 0.0;
    for (uint step = 0u; step < maxSteps; ++step) {
        float d = sceneQuery(origin + t * direction, objectCount, boundThreshold);
        if (d < hitEpsilon) return MarchResult(t, step + 1u, kCostHit, kNoObject);
        if (isnan(d) || isinf(d)) return MarchResult(t, step + 1u, kCostNonFinite, kNoObject);
        t += d;
        if (t > maxDistance) return MarchResult(t, step + 1u, 0u, kNoObject);
    }
    return MarchResult(t, maxSteps, kCostStepLimit, kNoObject);
}

#endif
