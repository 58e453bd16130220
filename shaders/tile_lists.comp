#version 460
#extension GL_GOOGLE_include_directive : require
#ifdef HART_SPLIT_STORAGE
#extension GL_EXT_nonuniform_qualifier : require
#endif
#extension GL_EXT_control_flow_attributes : require
// The tiled compute path's list pass: for every 4x4 patch of pixels of the current band of rows,
// the list of every object whose world bounding sphere, grown by twice the hit epsilon, touches
// the patch's frustum, taken from the BVH leaves whose grown boxes (or spheres) touch it, or
// without a BVH from every object. trace.comp's rays then gather from their patch's short list,
// which they agree on, instead of each walking the BVH on its own.
// Lists per patch, not per 8x8 tile: every ray tests every object of its list, and a patch's
// frustum touches about half as many objects as a tile's once objects are a few pixels wide. But
// one invocation lists a whole tile's four patches: it walks the BVH once, by the tile's frustum,
// and tests each leaf and object it reaches against the four patches' frusta at once (they share
// their planes), so that the walk's upper levels and every object's load are paid once per tile,
// not per patch. A node is entered while its bound reaches the frustum of a patch whose list has
// not overflowed, so where node bounds nest (the binned builder's) each patch's list, and whether
// it overflows, is what a walk of its own would have given; the paper builder's bounds need not
// nest, and there a patch may overflow at a leaf that its own walk would have culled higher up.
// A separate dispatch, not a pre-pass in the trace workgroup's shared memory: the builders run
// whole SIMD groups instead of 4 of 64 invocations, and the trace shader needs no workgroup
// barrier, which lavapipe runs as a coroutine switch of every invocation (docs/scaling-history.md).

#include "gpu_types.h"
#include "frame_push.glsl"
#include "camera_ray.glsl"
#include "bvh_traversal.glsl"
#include "tile_lists.glsl"

layout(local_size_x = kTileListGroupWidth, local_size_y = kTileListGroupHeight) in;

layout(std430, set = 0, binding = kBindingTileLists) writeonly buffer TileListBuffer { GpuTileList tileLists[]; };

// The frusta of a tile and of its 2x2 patches: through the camera, the planes that hold the rays
// of the tile's pixel-column edges x0, x0 + 4, x0 + 8 and of its row edges (clipped to the image
// and the band), normals towards increasing pixel x (y). A pinhole camera's rays through one
// column edge lie in one plane, so the patches share their planes with the tile and each other.
// Rays go through pixel centres, half a pixel inside, so rounding cannot put one outside.
struct TileFrustum {
    vec3 column[3];
    vec3 row[3];
};

TileFrustum tileFrustum(uvec2 first, uvec2 end) {
    TileFrustum f;
    float top = float(first.y), bottom = float(first.y + kTileListTileSize);
    float left = float(first.x), right = float(first.x + kTileListTileSize);
    [[unroll]] for (uint k = 0u; k < 3u; ++k) {
        float x = float(min(first.x + k * kTileListPatchSize, end.x));
        float y = float(min(first.y + k * kTileListPatchSize, end.y));
        vec3 n = normalize(cross(cameraRayDirection(frame, vec2(x, top)), cameraRayDirection(frame, vec2(x, bottom))));
        f.column[k] = dot(n, frame.cameraRight.xyz) < 0.0 ? -n : n;
        n = normalize(cross(cameraRayDirection(frame, vec2(left, y)), cameraRayDirection(frame, vec2(right, y))));
        f.row[k] = dot(n, frame.cameraUp.xyz) > 0.0 ? -n : n; // pixel y grows downwards
    }
    return f;
}

// The patches of the tile (bit y * 2 + x) that hold a pixel of the image and the band.
uint tilePatches(uvec2 first, uvec2 end) {
    bool secondColumn = first.x + kTileListPatchSize < end.x, secondRow = first.y + kTileListPatchSize < end.y;
    return 1u | (secondColumn ? 2u : 0u) | (secondRow ? 4u : 0u) | (secondColumn && secondRow ? 8u : 0u);
}

// The slack that keeps rays on a plane (rounding in the edge directions) inside.
float planeSlack(vec3 offset) { return 1e-5 * (abs(offset.x) + abs(offset.y) + abs(offset.z)); }

// Where a bound lies across each of the tile's planes: the least and greatest signed distance of
// its points, grown by the slack.
struct PlaneSpans {
    vec2 column[3], row[3];
};

PlaneSpans sphereSpans(TileFrustum f, vec3 origin, vec3 centre, float radius) {
    vec3 offset = centre - origin;
    float reach = radius + planeSlack(offset);
    PlaneSpans s;
    [[unroll]] for (uint k = 0u; k < 3u; ++k) {
        s.column[k] = dot(f.column[k], offset) + vec2(-reach, reach);
        s.row[k] = dot(f.row[k], offset) + vec2(-reach, reach);
    }
    return s;
}

PlaneSpans boxSpans(TileFrustum f, vec3 origin, vec3 centre, vec3 halfExtent) {
    vec3 offset = centre - origin;
    float slack = planeSlack(offset);
    PlaneSpans s;
    [[unroll]] for (uint k = 0u; k < 3u; ++k) {
        float column = dot(abs(f.column[k]), halfExtent) + slack, row = dot(abs(f.row[k]), halfExtent) + slack;
        s.column[k] = dot(f.column[k], offset) + vec2(-column, column);
        s.row[k] = dot(f.row[k], offset) + vec2(-row, row);
    }
    return s;
}

// The patches, among patches, whose frusta the bound reaches: past the near side of the patch's
// first column (row) edge and not wholly past its second.
uint patchBits(PlaneSpans s, uint patches) {
    uint bits = 0u;
    [[unroll]] for (uint p = 0u; p < 4u; ++p) {
        uint x = p % 2u, y = p / 2u;
        if (s.column[x].y >= 0.0 && s.column[x + 1u].x <= 0.0 && s.row[y].y >= 0.0 && s.row[y + 1u].x <= 0.0) bits |= 1u << p;
    }
    return bits & patches;
}

// Node n's bound, grown by pad, across the tile's planes.
PlaneSpans nodeSpans(uint n, TileFrustum f, vec3 origin, float pad) {
    if (kBvhKind == kBvhSphere) return sphereSpans(f, origin, bvhNode(n, boundA).xyz, bvhNode(n, boundA).w + pad);
    return boxSpans(f, origin, 0.5 * (bvhNode(n, boundA).xyz + bvhNode(n, boundB).xyz), 0.5 * (bvhNode(n, boundB).xyz - bvhNode(n, boundA).xyz) + pad);
}

// Object i's bounding sphere in world space: p = s^2 M^T (q - o) inverts q = M p + o, M = R^T / s.
vec4 worldBoundSphere(uint i) {
    vec4 sphere = objectBoundSphere(i);
    vec3 q = sphere.xyz - vec3(sceneObject(i, worldToObject0).w, sceneObject(i, worldToObject1).w, sceneObject(i, worldToObject2).w);
    float scale = objectScale(i);
    vec3 p = q.x * sceneObject(i, worldToObject0).xyz + q.y * sceneObject(i, worldToObject1).xyz + q.z * sceneObject(i, worldToObject2).xyz;
    return vec4(scale * scale * p, sphere.w * scale);
}

// The patches, among patches, whose frusta object i's bounding sphere (world), grown by pad,
// touches; sphere is that sphere, ungrown.
uint objectPatchBits(uint i, TileFrustum f, vec3 origin, float pad, uint patches, out vec4 sphere) {
    g_boundEvals += 1u;
    sphere = worldBoundSphere(i);
    return patchBits(sphereSpans(f, origin, sphere.xyz, sphere.w + pad), patches);
}

// A reached object's sphere as the lists keep it: grown by pad (twice what the ray grows the
// object's own bounds by) and by slack for the rounding of its transform (relative to the
// coordinates' size) and of the rays' test (relative to the distance, rayPassesSphere), so that a
// ray rejects by it only objects it cannot reach.
vec4 listedSphere(vec4 sphere, vec3 origin, float pad) {
    float slack = 1e-5 * (sphere.w + length(sphere.xyz) + distance(sphere.xyz, origin));
    return vec4(sphere.xyz, sphere.w + pad + slack);
}

// The lists of the tile's four patches (bit p: patch p % 2, p / 2), as the list pass fills them.
uint g_list[4];
uint g_count[4];
uint g_overflowed = 0u; // patches whose frustum touches more than their list holds

// Appends object i to the lists of the patches in bits, except those that overflow with it.
void appendObject(uint i, uint bits, vec4 listed) {
    [[unroll]] for (uint p = 0u; p < 4u; ++p) {
        if ((bits & (1u << p)) == 0u) continue;
        if (g_count[p] == kTileListSize) {
            g_overflowed |= 1u << p; // one more object reaches the frustum than the list holds
            continue;
        }
        tileLists[g_list[p]].objects[g_count[p]] = i;
        tileLists[g_list[p]].spheres[g_count[p]] = listed;
        g_count[p] += 1u;
    }
}

void main() {
    uvec2 first = gl_GlobalInvocationID.xy * kTileListTileSize + uvec2(0u, frame.band.x);
    uvec2 end = uvec2(frame.sizes.x, bandEnd());
    // Tiles past the image's edge have no pixel to serve (the band's last row of workgroups).
    if (first.x >= end.x || first.y >= end.y) return;
    uint patches = tilePatches(first, end);
    [[unroll]] for (uint p = 0u; p < 4u; ++p) {
        g_list[p] = tileListIndex(first + uvec2(p % 2u, p / 2u) * kTileListPatchSize);
        g_count[p] = 0u;
    }
    TileFrustum f = tileFrustum(first, end);
    vec3 origin = frame.cameraOrigin.xyz;
    float pad = 2.0 * frame.march.x; // as pushNodeIfReached grows nodes (and more than objectInterval grows objects)
    if (kBvhKind != kBvhNone) {
        // Stackless, in depth-first order: a culled node or a finished leaf continues at its skip
        // index (the node after its subtree), an entered interior node at its left child.
        uint last = bvhNode(0, link).z;
        for (uint n = 0u; n < last && g_overflowed != patches;) {
            g_nodesVisited += 1u;
            // The patches with room whose frusta reach the node: by the patches, not the tile's
            // outer planes, which also pass bounds behind the camera that no patch's frustum
            // reaches (its planes meet at the camera).
            uint reached = patchBits(nodeSpans(n, f, origin, pad), patches & ~g_overflowed);
            uvec4 link = bvhNode(n, link);
            if (link.y == 0u) {
                n = reached == 0u ? link.z : n + 1u;
                continue;
            }
            n = link.z;
            // A patch that the leaf's objects could take past its list's size overflows, as a walk
            // of its own would have decided there.
            [[unroll]] for (uint p = 0u; p < 4u; ++p) {
                if ((reached & (1u << p)) != 0u && g_count[p] + link.y > kTileListSize) g_overflowed |= 1u << p;
            }
            reached &= ~g_overflowed;
            if (reached == 0u) continue;
            for (uint i = link.x; i < link.x + link.y; ++i) {
                vec4 sphere;
                uint bits = objectPatchBits(i, f, origin, pad, reached, sphere);
                if (bits != 0u) appendObject(i, bits, listedSphere(sphere, origin, pad));
            }
        }
    } else {
        for (uint i = 0u; i < frame.sizes.z && g_overflowed != patches; ++i) {
            vec4 sphere;
            uint bits = objectPatchBits(i, f, origin, pad, patches & ~g_overflowed, sphere);
            if (bits != 0u) appendObject(i, bits, listedSphere(sphere, origin, pad));
        }
    }
    // An overflowed list sends its rays to their own traversal (ray_cull.glsl). The tile's work is
    // counted once, in its first patch's header.
    [[unroll]] for (uint p = 0u; p < 4u; ++p) {
        if ((patches & (1u << p)) == 0u) continue;
        uint count = (g_overflowed & (1u << p)) != 0u ? kTileListSize + 1u : g_count[p];
        tileLists[g_list[p]].header = p == 0u ? uvec4(count, g_nodesVisited, g_boundEvals, 0u) : uvec4(count, 0u, 0u, 0u);
    }
}
