// Pixel colours for the shading modes (kShading* in gpu_types.h).
#ifndef HART_SHADING_GLSL
#define HART_SHADING_GLSL

#include "scene_distance.glsl"

// The paper's look: flat object colour plus white * steps * 0.04, normalized by its largest
// component so the brightest channel is 1.
vec3 shadePaper(vec3 objectColor, uint steps) {
    vec3 c = objectColor + vec3(float(steps) * 0.04);
    return c / max(c.r, max(c.g, c.b));
}

// Normal of the hit object by the tetrahedron technique: four evaluations instead of six for
// central differences, of that object's exact SDF (an early out's bound distance would bend it).
// The offset h follows the pixel's footprint at the hit (footprint: the pixel's width at unit
// distance), so a normal averages over what the pixel covers: fractal surfaces then shade
// smoothly instead of as per-pixel noise that any change in the step sequence reshuffles.
// A loop the compiler may not unroll: the SDF is inlined once instead of four times, which keeps
// the pipeline's compile time (tens of seconds per copy on lavapipe's LLVM) and code size down.
vec3 objectNormal(uint object, vec3 p, float t, float footprint) {
    float h = max(0.0005, 0.5 * t * footprint);
    const vec3 vertices[4] = vec3[4](vec3(1.0, -1.0, -1.0), vec3(-1.0, -1.0, 1.0), vec3(-1.0, 1.0, -1.0), vec3(1.0));
    vec3 n = vec3(0.0);
    [[dont_unroll]] for (uint i = 0u; i < 4u; ++i) n += vertices[i] * exactObjectDistance(object, p + vertices[i] * h);
    return normalize(n);
}

vec3 shadeLit(vec3 objectColor, vec3 normal, vec3 viewDirection) {
    const vec3 light = normalize(vec3(0.6, 0.8, 0.4));
    float diffuse = max(dot(normal, light), 0.0);
    float rim = 0.15 * max(dot(normal, -viewDirection), 0.0);
    return objectColor * (0.2 + 0.8 * diffuse) + vec3(rim * 0.2);
}

// Step-count heatmap on a fixed log scale (1 step = dark blue, 1023+ = red), so images of
// different configurations compare by eye; the ramp is gpu_types.h's kStepRamp*, which the
// legend strip (hart render --legend) draws too.
vec3 shadeSteps(uint steps) {
    float x = clamp(log2(float(steps) + 1.0) / kStepRampLog2Range, 0.0, 1.0);
    const vec3 stops[5] = vec3[5](kStepRamp0, kStepRamp1, kStepRamp2, kStepRamp3, kStepRamp4);
    float s = x * 4.0;
    int i = min(int(s), 3);
    return mix(stops[i], stops[i + 1], s - float(i));
}

#endif
