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
// relaxation w > 0: over-relaxed sphere tracing (Keinert et al. 2014). Steps of (1 + w) d may leave
// the sphere the distance proved empty; where the next sample's sphere does not reach back to
// the last one's, the gap between them is unproven, so t goes back to the last sphere's edge and
// the ray continues unrelaxed until the distance grows again (it has passed what stopped it).
// w = 0 is exactly the plain march.
MarchResult march(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps, uint objectCount,
                  float boundThreshold, float relaxation) {
    float t = 0.0;
    float stepFactor = 1.0 + relaxation;
    bool relaxed = relaxation > 0.0;
    float lastDistance = 0.0;
    float lastStep = 0.0;
    for (uint step = 0u; step < maxSteps; ++step) {
        float d = sceneQuery(origin + t * direction, objectCount, boundThreshold);
        if (relaxed && lastDistance + d < lastStep) {
            t -= lastStep - lastDistance;
            relaxed = false;
            lastStep = lastDistance; // the step back: from the last sample to its sphere's edge
            continue;
        }
        if (d < hitEpsilon) return MarchResult(t, step + 1u, kCostHit, kNoObject);
        if (isnan(d) || isinf(d)) return MarchResult(t, step + 1u, kCostNonFinite, kNoObject);
        // Relax again once the ray moves away from what stopped it (the distance grows).
        if (relaxation > 0.0 && d > lastDistance) relaxed = true;
        lastDistance = d;
        lastStep = relaxed ? stepFactor * d : d;
        t += lastStep;
        if (t > maxDistance) return MarchResult(t, step + 1u, 0u, kNoObject);
    }
    return MarchResult(t, maxSteps, kCostStepLimit, kNoObject);
}

#endif
