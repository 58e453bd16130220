// CSG groups: the one evaluator of a group's tree, shared by every path (the march, the tiled
// path's list march, normals, colours and the scene probe). The host flattens each group into a
// post-order program of GpuCsgNode records (app/accel/csg_program.cpp): no recursion here, a
// stack of kCsgStackSize distances, which the host has checked the program fits.
#ifndef HART_CSG_EVAL_GLSL
#define HART_CSG_EVAL_GLSL

#include "affine.glsl"
#include "sdf_primitives.glsl"

layout(std430, set = 0, binding = kBindingCsgNodes) readonly buffer CsgNodeBuffer { GpuCsgNode csgNodes[]; };

// max(k - |a - b|, 0)^2 / (4k): how far the quadratic smooth minimum lies below the hard one (at
// most k / 4, where a = b); 0 for the hard operator, k = 0.
float csgBlendKernel(float a, float b, float k) {
    if (k <= 0.0) return 0.0;
    float h = max(k - abs(a - b), 0.0);
    return h * h * 0.25 / k;
}

// The operator's distance from its left (a) and right (b) operands: gpu_types.h, kCsg*.
float csgCombine(uint op, float a, float b, float k) {
    if (op == kCsgSubtraction) b = -b;
    float s = op == kCsgUnion ? 1.0 : -1.0;
    return s * (min(s * a, s * b) - csgBlendKernel(a, b, k));
}

// The weight of the right operand's colour in the operator's: 0 where the left operand decides
// the distance, 1 where the right does, and across the blend region the quadratic ramp h^2 / 2
// from the losing side, h = max(k - |a - b'|, 0) / k (the blend LipschitzPruning shades with).
float csgRightWeight(uint op, float a, float b, float k) {
    if (op == kCsgSubtraction) b = -b;
    float s = op == kCsgUnion ? 1.0 : -1.0;
    float x = s * a, y = s * b;
    float h = k > 0.0 ? max(k - abs(x - y), 0.0) / k : 0.0;
    float m = 0.5 * h * h;
    return x < y ? m : 1.0 - m;
}

float csgLeafDistance(uint n, vec3 p) {
    vec3 q = affineRows(csgNodes[n].toLeaf0, csgNodes[n].toLeaf1, csgNodes[n].toLeaf2, p);
    return primitiveDistance(csgNodes[n].info.y, q, csgNodes[n].params0, csgNodes[n].params1) * csgNodes[n].color.w;
}

// The group's distance at p (in the group's frame): records [first, first + count).
float csgDistance(uint first, uint count, vec3 p) {
    float stack[kCsgStackSize];
    uint top = 0u;
    for (uint n = first; n < first + count; ++n) {
        uint op = csgNodes[n].info.x;
        if (op == kCsgLeaf) {
            stack[top++] = csgLeafDistance(n, p);
            continue;
        }
        --top;
        float a = stack[top - 1u], b = stack[top];
        if (csgNodes[n].info.w != 0u) { float swap = a; a = b; b = swap; }
        stack[top - 1u] = csgCombine(op, a, b, csgNodes[n].params0.x);
    }
    return stack[0];
}

// The group's colour at p: each leaf's colour, blended at each operator by csgRightWeight. Run
// once per hit pixel.
vec3 csgColor(uint first, uint count, vec3 p) {
    float stack[kCsgStackSize];
    vec3 colors[kCsgStackSize];
    uint top = 0u;
    for (uint n = first; n < first + count; ++n) {
        uint op = csgNodes[n].info.x;
        if (op == kCsgLeaf) {
            stack[top] = csgLeafDistance(n, p);
            colors[top] = csgNodes[n].color.rgb;
            ++top;
            continue;
        }
        --top;
        float a = stack[top - 1u], b = stack[top];
        vec3 ca = colors[top - 1u], cb = colors[top];
        if (csgNodes[n].info.w != 0u) {
            float swap = a; a = b; b = swap;
            vec3 swapColor = ca; ca = cb; cb = swapColor;
        }
        float k = csgNodes[n].params0.x;
        colors[top - 1u] = mix(ca, cb, csgRightWeight(op, a, b, k));
        stack[top - 1u] = csgCombine(op, a, b, k);
    }
    return colors[0];
}

// An object's own distance in its frame: a primitive's SDF, or a group's program.
float objectSdf(uint type, vec3 q, vec4 a, vec4 b) {
    if (type == kPrimCsg) return csgDistance(uint(a.x), uint(a.y), q);
    return primitiveDistance(type, q, a, b);
}

#endif
