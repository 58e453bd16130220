#version 460
#extension GL_GOOGLE_include_directive : require
// The sphere tracer as a compute shader: kTraceTileSize^2 pixels per workgroup, written to a
// storage image. The same pixel code as the fragment path (trace_pixel.glsl); on GPUs with few
// units that run fragment shaders (data-centre parts) this path can use the whole chip.
//
// The tiled variant (kTileCull, with ray culling) first lists, in shared memory, every object
// whose bounds touch the frustum of each 4x4 quarter of the tile (four invocations build the four
// lists at once), so that neighbouring rays gather from one short list they agree on instead of
// each walking the BVH on its own. Quarters, not the whole tile: every ray tests every object of
// its list, and a quarter's frustum touches about half as many objects as the tile's once objects
// are a few pixels wide. The list keeps each object's world bounding sphere beside it, so a ray
// rejects most entries from shared memory and reads an object's own bounds only where that hits.

#include "gpu_types.h"
#include "trace_pixel.glsl"

layout(local_size_x = kTraceTileSize, local_size_y = kTraceTileSize) in;

layout(constant_id = 4) const bool kTileCull = false;

layout(set = 0, binding = kBindingTraceImage, rgba8) uniform writeonly image2D traceImage;

const uint kQuarterSize = 4u;                              // pixels per side of a list's patch
const uint kQuartersPerSide = kTraceTileSize / kQuarterSize;
const uint kQuarters = kQuartersPerSide * kQuartersPerSide;
shared uint s_tileObjects[kQuarters][kTileListSize];
shared uint s_tileCount[kQuarters]; // kTileListSize + 1: the list overflowed (a leaf that touches the frustum did not fit)
// Each listed object's bounding sphere in world space, grown by the ray's pad and by rounding
// slack: a ray that misses it misses the object's own bounds, so the ray's gather rejects most of
// the list from shared memory without the object-space interval (objectInterval).
shared vec4 s_tileSpheres[kQuarters][kTileListSize];

uint g_quarter = 0u; // this invocation's quarter of the tile
uint tileListObject(uint k) { return s_tileObjects[g_quarter][k]; }
vec4 tileListSphere(uint k) { return s_tileSpheres[g_quarter][k]; }

// The frustum of pixels first..last: four planes through the camera, inward normals, through
// the rays of its outer pixel corners. Its rays go through pixel centres, half a pixel inside, so
// rounding cannot put one outside, and even a one-pixel column has a proper frustum.
struct TileFrustum {
    vec3 normal[4];
};

TileFrustum tileFrustum(uvec2 first, uvec2 last) {
    vec2 lo = vec2(first), hi = vec2(last + 1u);
    vec3 corner[4] = vec3[4](cameraRayDirection(frame, lo), cameraRayDirection(frame, vec2(hi.x, lo.y)),
                             cameraRayDirection(frame, hi), cameraRayDirection(frame, vec2(lo.x, hi.y)));
    vec3 inside = corner[0] + corner[2];
    TileFrustum f;
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = normalize(cross(corner[k], corner[(k + 1u) % 4u]));
        f.normal[k] = dot(n, inside) < 0.0 ? -n : n;
    }
    return f;
}

// Whether the box (centre, half extent; world) lies wholly outside one of the planes. The slack
// keeps rays on a plane (rounding in the corner directions) inside.
bool boxOutside(TileFrustum f, vec3 origin, vec3 centre, vec3 halfExtent) {
    vec3 offset = centre - origin;
    float slack = 1e-5 * (abs(offset.x) + abs(offset.y) + abs(offset.z));
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = f.normal[k];
        if (dot(n, offset) + dot(abs(n), halfExtent) < -slack) return true;
    }
    return false;
}

bool sphereOutside(TileFrustum f, vec3 origin, vec3 centre, float radius) {
    vec3 offset = centre - origin;
    float slack = 1e-5 * (abs(offset.x) + abs(offset.y) + abs(offset.z));
    for (uint k = 0u; k < 4u; ++k) {
        if (dot(f.normal[k], offset) < -(radius + slack)) return true;
    }
    return false;
}

// Object i's bounding sphere in world space: p = s^2 M^T (q - o) inverts q = M p + o, M = R^T / s.
vec4 worldBoundSphere(uint i) {
    vec3 q = objects[i].boundSphere.xyz - vec3(objects[i].worldToObject0.w, objects[i].worldToObject1.w, objects[i].worldToObject2.w);
    float scale = objects[i].color.w;
    vec3 p = q.x * objects[i].worldToObject0.xyz + q.y * objects[i].worldToObject1.xyz + q.z * objects[i].worldToObject2.xyz;
    return vec4(scale * scale * p, objects[i].boundSphere.w * scale);
}

// Whether object i's bounding sphere (world), grown by pad, touches the frustum; sphere is that
// sphere, ungrown.
bool objectReached(uint i, TileFrustum f, vec3 origin, float pad, out vec4 sphere) {
    g_boundEvals += 1u;
    sphere = worldBoundSphere(i);
    return !sphereOutside(f, origin, sphere.xyz, sphere.w + pad);
}

// Appends a reached object to the quarter's list. Its sphere is kept grown by pad (twice what the
// ray grows the object's own bounds by) and by slack for the rounding of its transform (relative
// to the coordinates' size) and of the rays' test (relative to the distance, rayPassesSphere), so
// that a ray rejects by it only objects it cannot reach.
void appendTileObject(uint quarter, inout uint count, uint i, vec4 sphere, vec3 origin, float pad) {
    float slack = 1e-5 * (sphere.w + length(sphere.xyz) + distance(sphere.xyz, origin));
    s_tileObjects[quarter][count] = i;
    s_tileSpheres[quarter][count] = vec4(sphere.xyz, sphere.w + pad + slack);
    ++count;
}

// Run by one invocation per quarter: the objects whose world bounding spheres, grown by twice the
// hit epsilon, touch the quarter's frustum, taken from the BVH leaves whose grown boxes (or
// spheres) touch it, or without a BVH from every object. A quarter wholly past the image's
// edge lists nothing (none of its invocations trace). Its node and bound tests are counted on the
// builder's own pixel (builders are the first four pixels of the tile's top row), so per-frame sums
// hold them, except where the image ends within those four pixels.
// Without a BVH each builder tests every object, still far fewer tests than every ray testing
// every object (the fragment path's ray culling without a BVH).
void buildTileList(uint quarter, uvec2 first) {
    if (first.x >= frame.sizes.x || first.y >= frame.sizes.y) {
        s_tileCount[quarter] = 0u;
        return;
    }
    uvec2 last = min(first + uvec2(kQuarterSize - 1u), frame.sizes.xy - 1u);
    TileFrustum f = tileFrustum(first, last);
    vec3 origin = frame.cameraOrigin.xyz;
    float pad = 2.0 * frame.march.x; // as pushNodeIfReached grows nodes (and more than objectInterval grows objects)
    uint count = 0u;
    bool overflow = false;
    if (kBvhNodeBound != kBvhNone) {
        // Stackless, in depth-first order: a culled node or a finished leaf continues at its skip
        // index (the node after its subtree), an entered interior node at its left child.
        uint end = nodes[0].link.z;
        for (uint n = 0u; n < end;) {
            g_nodesVisited += 1u; // the pre-pass's work lands on the builder's pixel: sums stay true
            bool outside = kBvhNodeBound == kBvhSphere
                ? sphereOutside(f, origin, nodes[n].boundA.xyz, nodes[n].boundA.w + pad)
                : boxOutside(f, origin, 0.5 * (nodes[n].boundA.xyz + nodes[n].boundB.xyz),
                             0.5 * (nodes[n].boundB.xyz - nodes[n].boundA.xyz) + pad);
            uvec4 link = nodes[n].link;
            if (!outside && link.y == 0u) {
                ++n;
                continue;
            }
            n = link.z;
            if (outside) continue;
            if (count + link.y > kTileListSize) {
                overflow = true;
                break;
            }
            for (uint i = link.x; i < link.x + link.y; ++i) {
                vec4 sphere;
                if (objectReached(i, f, origin, pad, sphere)) appendTileObject(quarter, count, i, sphere, origin, pad);
            }
        }
    } else {
        for (uint i = 0u; i < frame.sizes.z; ++i) {
            vec4 sphere;
            if (!objectReached(i, f, origin, pad, sphere)) continue;
            if (count == kTileListSize) {
                overflow = true; // one more object reaches the frustum than the list holds
                break;
            }
            appendTileObject(quarter, count, i, sphere, origin, pad);
        }
    }
    s_tileCount[quarter] = overflow ? kTileListSize + 1u : count;
}

void main() {
    if (kTileCull && kTraversal == kTraversalRay) {
        // Every invocation reaches the barrier, those past the image's edge too.
        uint builder = gl_LocalInvocationIndex;
        if (builder < kQuarters) {
            uvec2 quarterOrigin = gl_WorkGroupID.xy * kTraceTileSize + kQuarterSize * uvec2(builder % kQuartersPerSide, builder / kQuartersPerSide);
            buildTileList(builder, quarterOrigin);
        }
        memoryBarrierShared();
        barrier();
        g_quarter = gl_LocalInvocationID.x / kQuarterSize + kQuartersPerSide * (gl_LocalInvocationID.y / kQuarterSize);
        g_useTileList = s_tileCount[g_quarter] <= kTileListSize;
        g_tileListCount = s_tileCount[g_quarter];
    }
    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x >= frame.sizes.x || pixel.y >= frame.sizes.y) return;
    imageStore(traceImage, ivec2(pixel), tracePixel(pixel));
}
