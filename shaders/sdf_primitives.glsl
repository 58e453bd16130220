// Every distance function in hart, written once. Exact SDFs from Inigo Quilez's list
// (iquilezles.org/articles/distfunctions) unless noted. The host never re-types these:
// anything it needs from them it asks the device for.
#ifndef HART_SDF_PRIMITIVES_GLSL
#define HART_SDF_PRIMITIVES_GLSL

float sdSphere(vec3 p, float r) { return length(p) - r; }

float sdBox(vec3 p, vec3 b) {
    vec3 q = abs(p) - b;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// b: outer half extents; r: edge radius.
float sdRoundBox(vec3 p, vec3 b, float r) {
    vec3 q = abs(p) - b + r;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - r;
}

float sdBoxFrame(vec3 p, vec3 b, float e) {
    p = abs(p) - b;
    vec3 q = abs(p + e) - e;
    return min(min(length(max(vec3(p.x, q.y, q.z), 0.0)) + min(max(p.x, max(q.y, q.z)), 0.0),
                   length(max(vec3(q.x, p.y, q.z), 0.0)) + min(max(q.x, max(p.y, q.z)), 0.0)),
               length(max(vec3(q.x, q.y, p.z), 0.0)) + min(max(q.x, max(q.y, p.z)), 0.0));
}

// t.x: major radius in the xz plane, t.y: minor radius.
float sdTorus(vec3 p, vec2 t) {
    vec2 q = vec2(length(p.xz) - t.x, p.y);
    return length(q) - t.y;
}

float sdLink(vec3 p, float le, float r1, float r2) {
    vec3 q = vec3(p.x, max(abs(p.y) - le, 0.0), p.z);
    return length(vec2(length(q.xy) - r1, q.z)) - r2;
}

// Segment from y = 0 to y = h.
float sdVerticalCapsule(vec3 p, float h, float r) {
    p.y -= clamp(p.y, 0.0, h);
    return length(p) - r;
}

float sdCappedCylinder(vec3 p, float h, float r) {
    vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(r, h);
    return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}

// c = (sin, cos) of the half angle at the apex (origin); base disc at y = -h.
float sdCone(vec3 p, vec2 c, float h) {
    vec2 q = h * vec2(c.x / c.y, -1.0);
    vec2 w = vec2(length(p.xz), p.y);
    vec2 a = w - q * clamp(dot(w, q) / dot(q, q), 0.0, 1.0);
    vec2 b = w - q * vec2(clamp(w.x / q.x, 0.0, 1.0), 1.0);
    float k = sign(q.y);
    float d = min(dot(a, a), dot(b, b));
    float s = max(k * (w.x * q.y - w.y * q.x), k * (w.y - q.y));
    return sqrt(d) * sign(s);
}

// IQ's exact octahedron.
float sdOctahedron(vec3 p, float s) {
    p = abs(p);
    float m = p.x + p.y + p.z - s;
    vec3 q;
    if (3.0 * p.x < m) q = p.xyz;
    else if (3.0 * p.y < m) q = p.yzx;
    else if (3.0 * p.z < m) q = p.zxy;
    else return m * 0.57735027;
    float k = clamp(0.5 * (q.z - q.y + s), 0.0, s);
    return length(vec3(q.x, q.y - s + k, q.z - k));
}

// Unit square base on y = 0 centred at the origin, apex at (0, h, 0). IQ's formula measures the
// slanted faces only; near the base it is not a distance (0.497 at 0.01 below the base's centre
// for h = 4), so rays from below stepped through it. Two exact corrections, the pyramid being
// convex and inside the column over its base: below y = 0 the nearest point is on the base
// square; inside, the nearest face may be the base (max with -y).
float sdPyramid(vec3 p, float h) {
    vec3 original = p;
    if (original.y < 0.0) {
        vec2 outsideBase = max(abs(original.xz) - 0.5, 0.0);
        return sqrt(original.y * original.y + dot(outsideBase, outsideBase));
    }
    float m2 = h * h + 0.25;
    p.xz = abs(p.xz);
    p.xz = (p.z > p.x) ? p.zx : p.xz;
    p.xz -= 0.5;
    vec3 q = vec3(p.z, h * p.y - 0.5 * p.x, h * p.x + 0.5 * p.y);
    float s = max(-q.x, 0.0);
    float t = clamp((q.y - 0.5 * p.z) / (m2 + 0.25), 0.0, 1.0);
    float a = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
    float b = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
    float d2 = min(q.y, -q.x * m2 - q.y * 0.5) > 0.0 ? 0.0 : min(a, b);
    float d = sqrt((d2 + q.z * q.z) / m2) * sign(max(q.z, -p.y));
    return d < 0.0 ? max(d, -original.y) : d;
}

// h.x: apothem in the xy plane, h.y: half depth along z. This is IQ's formula with its sign
// intact: the paper's copy dropped the sign(p.y - h.x) factor and lost the end caps.
float sdHexPrism(vec3 p, vec2 h) {
    const vec3 k = vec3(-0.8660254, 0.5, 0.57735);
    p = abs(p);
    p.xy -= 2.0 * min(dot(k.xy, p.xy), 0.0) * k.xy;
    vec2 d = vec2(length(p.xy - vec2(clamp(p.x, -k.z * h.x, k.z * h.x), h.x)) * sign(p.y - h.x), p.z - h.y);
    return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}

// Power-8 Mandelbulb, IQ's trigonometry-free form: 10 iterations, bail out at |w|^2 > 256,
// running derivative dz = 8 |w|^7 dz + 1, distance 0.25 log(m) sqrt(m) / dz.
// One fix: far from the set that estimate tends to 0.5 r ln r, more than r itself (9.1 at
// r = 8.5), so rays from the paper's farther cameras stepped through whole Mandelbulbs. The set
// lies within kMandelbulbSetRadius, so |p| - kMandelbulbSetRadius is a true lower bound there;
// beyond half a unit outside that sphere the smaller of the two is returned.
float sdMandelbulb(vec3 p) {
    float outside = length(p) - kMandelbulbSetRadius;
    vec3 w = p;
    float m = dot(w, w);
    float dz = 1.0;
    for (int i = 0; i < 10; i++) {
        float m2 = m * m;
        float m4 = m2 * m2;
        dz = 8.0 * sqrt(m4 * m2 * m) * dz + 1.0;

        float x = w.x; float x2 = x * x; float x4 = x2 * x2;
        float y = w.y; float y2 = y * y; float y4 = y2 * y2;
        float z = w.z; float z2 = z * z; float z4 = z2 * z2;

        // On the y axis k3 = 0 and k2 is infinite: 0 * inf made NaN distances (rays straight down
        // the axis ended as non-finite misses). Clamped, k2 stays finite and every term it scales
        // has a factor x or z, so the axis maps as it should; the clamp reaches 0.003 from the axis.
        float k3 = max(x2 + z2, 1e-5);
        float k2 = inversesqrt(k3 * k3 * k3 * k3 * k3 * k3 * k3);
        float k1 = x4 + y4 + z4 - 6.0 * y2 * z2 - 6.0 * x2 * y2 + 2.0 * z2 * x2;
        float k4 = x2 - y2 + z2;

        w.x = p.x + 64.0 * x * y * z * (x2 - z2) * k4 * (x4 - 6.0 * x2 * z2 + z4) * k1 * k2;
        w.y = p.y + -16.0 * y2 * k3 * k4 * k4 + k1 * k1;
        w.z = p.z + -8.0 * y * k4 * (x4 * x4 - 28.0 * x4 * x2 * z2 + 70.0 * x4 * z4 - 28.0 * x2 * z2 * z4 + z4 * z4) * k1 * k2;

        m = dot(w, w);
        if (m > 256.0) break;
    }
    float estimate = 0.25 * log(m) * sqrt(m) / dz;
    return outside > 0.5 ? min(estimate, outside) : estimate;
}

// A box whose four edges along y are rounded by radii of their own (c: the edges at +x+z, +x-z,
// -x+z, -x-z) and whose top and bottom edges by e: a rounded rectangle in xz (IQ's sdRoundBox 2D
// with four radii) extruded along y with rounded caps (IQ's opExtrusion, rounded). b: half
// extents. LipschitzPruning's box primitive (its shaders/common.glsl), with one rounding for both caps.
float sdBevelBox(vec3 p, vec3 b, float e, vec4 c) {
    vec2 side = p.x > 0.0 ? c.xy : c.zw;
    float r = p.z > 0.0 ? side.x : side.y;
    vec2 q = abs(p.xz) - b.xz + r;
    float d = min(max(q.x, q.y), 0.0) + length(max(q, 0.0)) - r;
    vec2 w = vec2(d + e, abs(p.y) - b.y + e);
    return min(max(w.x, w.y), 0.0) + length(max(w, 0.0)) - e;
}

// The primitive types the scene has, bit kPrim* for each (kPrimCsg's: it has a group; a group's
// leaves set theirs), and kCsgFramedLeaves where a group's leaf is rotated or scaled. A trace
// pipeline is built per scene with these (app/render/scene_buffers.h), so its distance code holds
// only the scene's SDFs: the trace shader inlines it at a dozen call sites, and on lavapipe
// compiling the SDFs no scene uses was most of a pipeline's compile time.
// With one type the dispatch goes too. kAllPrimitiveTypes: any scene.
layout(constant_id = kSpecPrimitiveTypes) const uint kPrimitiveTypes = kAllPrimitiveTypes;

bool scenePrimitiveType(uint type) { return (kPrimitiveTypes & (1u << type)) != 0u; }

// Distance to primitive `type` in its own frame. a, b: parameters packed by app/scene_gpu.cpp.
// b (objectParams1) is read by the bevel box alone.
float primitiveDistance(uint type, vec3 p, vec4 a, vec4 b) {
    // Constant once specialised: a scene of one primitive type switches on a constant.
    uint leafTypes = kPrimitiveTypes & ((1u << kPrimCount) - 1u);
    if (bitCount(leafTypes) == 1) type = uint(findLSB(leafTypes));
    switch (type) {
    case kPrimSphere: if (scenePrimitiveType(kPrimSphere)) return sdSphere(p, a.x); break;
    case kPrimBox: if (scenePrimitiveType(kPrimBox)) return sdBox(p, a.xyz); break;
    case kPrimRoundBox: if (scenePrimitiveType(kPrimRoundBox)) return sdRoundBox(p, a.xyz, a.w); break;
    case kPrimBoxFrame: if (scenePrimitiveType(kPrimBoxFrame)) return sdBoxFrame(p, a.xyz, a.w); break;
    case kPrimTorus: if (scenePrimitiveType(kPrimTorus)) return sdTorus(p, a.xy); break;
    case kPrimLink: if (scenePrimitiveType(kPrimLink)) return sdLink(p, a.x, a.y, a.z); break;
    case kPrimCapsule: if (scenePrimitiveType(kPrimCapsule)) return sdVerticalCapsule(p, a.x, a.y); break;
    case kPrimCappedCylinder: if (scenePrimitiveType(kPrimCappedCylinder)) return sdCappedCylinder(p, a.x, a.y); break;
    case kPrimCone: if (scenePrimitiveType(kPrimCone)) return sdCone(p, a.xy, a.z); break;
    case kPrimOctahedron: if (scenePrimitiveType(kPrimOctahedron)) return sdOctahedron(p, a.x); break;
    case kPrimPyramid: if (scenePrimitiveType(kPrimPyramid)) return sdPyramid(p, a.x); break;
    case kPrimHexPrism: if (scenePrimitiveType(kPrimHexPrism)) return sdHexPrism(p, a.xy); break;
    case kPrimMandelbulb: if (scenePrimitiveType(kPrimMandelbulb)) return sdMandelbulb(p); break;
    case kPrimBevelBox: if (scenePrimitiveType(kPrimBevelBox)) return sdBevelBox(p, a.xyz, a.w, b); break;
    }
    return 1e30;
}

#endif
