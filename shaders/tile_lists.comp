#version 460
#extension GL_GOOGLE_include_directive : require
// The tiled compute path's list pass: one invocation per 4x4 patch of pixels of the current band
// of rows lists every object whose world bounding sphere, grown by twice the hit epsilon, touches
// the patch's frustum, taken from the BVH leaves whose grown boxes (or spheres) touch it, or
// without a BVH from every object. trace.comp's rays then gather from their patch's short list,
// which they agree on, instead of each walking the BVH on its own.
// Patches, not whole 8x8 tiles: every ray tests every object of its list, and a patch's frustum
// touches about half as many objects as a tile's once objects are a few pixels wide. A separate
// dispatch, not a pre-pass in the trace workgroup's shared memory: the builders run at the full
// SIMD width instead of 4 of 64 invocations, and the trace shader needs no workgroup barrier,
// which lavapipe runs as a coroutine switch of every invocation (README, "Scaling").

#include "gpu_types.h"
#include "frame_push.glsl"
#include "camera_ray.glsl"
#include "bvh_traversal.glsl"
#include "tile_lists.glsl"

layout(local_size_x = kTileListGroupSize, local_size_y = kTileListGroupSize) in;

layout(std430, set = 0, binding = kBindingTileLists) writeonly buffer TileListBuffer { GpuTileList tileLists[]; };

// The frustum of pixels first..last: four planes through the camera, inward normals, through
// the rays of its outer pixel corners. Its rays go through pixel centres, half a pixel inside, so
// rounding cannot put one outside, and even a one-pixel column has a proper frustum.
struct PatchFrustum {
    vec3 normal[4];
};

PatchFrustum patchFrustum(uvec2 first, uvec2 last) {
    vec2 lo = vec2(first), hi = vec2(last + 1u);
    vec3 corner[4] = vec3[4](cameraRayDirection(frame, lo), cameraRayDirection(frame, vec2(hi.x, lo.y)),
                             cameraRayDirection(frame, hi), cameraRayDirection(frame, vec2(lo.x, hi.y)));
    vec3 inside = corner[0] + corner[2];
    PatchFrustum f;
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = normalize(cross(corner[k], corner[(k + 1u) % 4u]));
        f.normal[k] = dot(n, inside) < 0.0 ? -n : n;
    }
    return f;
}

// Whether the box (centre, half extent; world) lies wholly outside one of the planes. The slack
// keeps rays on a plane (rounding in the corner directions) inside.
bool boxOutside(PatchFrustum f, vec3 origin, vec3 centre, vec3 halfExtent) {
    vec3 offset = centre - origin;
    float slack = 1e-5 * (abs(offset.x) + abs(offset.y) + abs(offset.z));
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = f.normal[k];
        if (dot(n, offset) + dot(abs(n), halfExtent) < -slack) return true;
    }
    return false;
}

bool sphereOutside(PatchFrustum f, vec3 origin, vec3 centre, float radius) {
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
bool objectReached(uint i, PatchFrustum f, vec3 origin, float pad, out vec4 sphere) {
    g_boundEvals += 1u;
    sphere = worldBoundSphere(i);
    return !sphereOutside(f, origin, sphere.xyz, sphere.w + pad);
}

// Appends a reached object to the list. Its sphere is kept grown by pad (twice what the ray grows
// the object's own bounds by) and by slack for the rounding of its transform (relative to the
// coordinates' size) and of the rays' test (relative to the distance, rayPassesSphere), so that a
// ray rejects by it only objects it cannot reach.
void appendObject(uint list, inout uint count, uint i, vec4 sphere, vec3 origin, float pad) {
    float slack = 1e-5 * (sphere.w + length(sphere.xyz) + distance(sphere.xyz, origin));
    tileLists[list].objects[count] = i;
    tileLists[list].spheres[count] = vec4(sphere.xyz, sphere.w + pad + slack);
    ++count;
}

void main() {
    uvec2 first = gl_GlobalInvocationID.xy * kTileListPatchSize + uvec2(0u, frame.band.x);
    // Patches past the image's edge have no pixel to serve (the band's last row of workgroups).
    if (first.x >= frame.sizes.x || first.y >= bandEnd()) return;
    uint list = tileListIndex(first);
    uvec2 last = min(first + uvec2(kTileListPatchSize - 1u), frame.sizes.xy - 1u);
    PatchFrustum f = patchFrustum(first, last);
    vec3 origin = frame.cameraOrigin.xyz;
    float pad = 2.0 * frame.march.x; // as pushNodeIfReached grows nodes (and more than objectInterval grows objects)
    uint count = 0u;
    bool overflow = false;
    if (kBvhNodeBound != kBvhNone) {
        // Stackless, in depth-first order: a culled node or a finished leaf continues at its skip
        // index (the node after its subtree), an entered interior node at its left child.
        uint end = nodes[0].link.z;
        for (uint n = 0u; n < end;) {
            g_nodesVisited += 1u;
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
                if (objectReached(i, f, origin, pad, sphere)) appendObject(list, count, i, sphere, origin, pad);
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
            appendObject(list, count, i, sphere, origin, pad);
        }
    }
    // An overflowed list sends its rays to their own traversal (ray_cull.glsl).
    tileLists[list].header = uvec4(overflow ? kTileListSize + 1u : count, g_nodesVisited, g_boundEvals, 0u);
}
