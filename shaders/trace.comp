#version 460
#extension GL_GOOGLE_include_directive : require
// The sphere tracer as a compute shader: kTraceTileSize^2 pixels per workgroup, written to a
// storage image. The same pixel code as the fragment path (trace_pixel.glsl); on GPUs with few
// units that run fragment shaders (data-centre parts) this path can use the whole chip.
//
// The tiled variant (kTileCull, with ray culling) first lists, in shared memory, every object
// whose bounds touch the tile's frustum, so that the tile's rays gather from one short list all
// of them agree on instead of each walking the BVH on its own.

#include "gpu_types.h"
#include "trace_pixel.glsl"

layout(local_size_x = kTraceTileSize, local_size_y = kTraceTileSize) in;

layout(constant_id = 4) const bool kTileCull = false;

layout(set = 0, binding = kBindingTraceImage, rgba8) uniform writeonly image2D traceImage;

shared uint s_tileObjects[kTileListSize];
shared uint s_tileCount; // kTileListSize + 1: the frustum touches more than the list holds

uint tileListObject(uint k) { return s_tileObjects[k]; }

// The tile's frustum: four planes through the camera, inward normals, through the rays of its
// corner pixels (the same directions its rays take, so every ray of the tile lies inside).
struct TileFrustum {
    vec3 normal[4];
};

TileFrustum tileFrustum(uvec2 first, uvec2 last) {
    vec3 corner[4] = vec3[4](cameraRayDirection(frame, vec2(first) + 0.5), cameraRayDirection(frame, vec2(last.x, first.y) + 0.5),
                             cameraRayDirection(frame, vec2(last) + 0.5), cameraRayDirection(frame, vec2(first.x, last.y) + 0.5));
    vec3 inside = corner[0] + corner[2];
    TileFrustum f;
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = cross(corner[k], corner[(k + 1u) % 4u]);
        // A one-pixel-wide tile has parallel corners: n = 0, a plane that rejects nothing.
        f.normal[k] = dot(n, inside) < 0.0 ? -n : n;
    }
    return f;
}

// Whether the box (centre, half extent; world) lies wholly outside one of the planes. The slack
// keeps rays on a plane (rounding in the corner directions) inside.
bool boxOutside(TileFrustum f, vec3 origin, vec3 centre, vec3 halfExtent) {
    vec3 offset = centre - origin;
    float slack = 1e-5 * length(offset);
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = f.normal[k];
        if (dot(n, offset) + dot(abs(n), halfExtent) < -slack * length(n)) return true;
    }
    return false;
}

bool sphereOutside(TileFrustum f, vec3 origin, vec3 centre, float radius) {
    vec3 offset = centre - origin;
    float slack = 1e-5 * length(offset);
    for (uint k = 0u; k < 4u; ++k) {
        vec3 n = f.normal[k];
        if (dot(n, offset) < -(radius + slack) * length(n)) return true;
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

// Run by one invocation of the workgroup: BVH leaves (or, without a BVH, objects) whose bounds,
// grown as the ray traversal grows them, touch the frustum.
void buildTileList(uvec2 first) {
    uvec2 last = min(first + uvec2(kTraceTileSize - 1u), frame.sizes.xy - 1u);
    TileFrustum f = tileFrustum(first, last);
    vec3 origin = frame.cameraOrigin.xyz;
    float pad = 2.0 * frame.march.x; // as pushNodeIfReached grows nodes
    uint count = 0u;
    bool overflow = false;
    if (kBvhNodeBound != kBvhNone) {
        uint stack[kBvhMaxDepth + 1u];
        uint top = 1u;
        stack[0] = 0u;
        while (top > 0u) {
            uint n = stack[--top];
            bool outside = kBvhNodeBound == kBvhSphere
                ? sphereOutside(f, origin, nodes[n].boundA.xyz, nodes[n].boundA.w + pad)
                : boxOutside(f, origin, 0.5 * (nodes[n].boundA.xyz + nodes[n].boundB.xyz),
                             0.5 * (nodes[n].boundB.xyz - nodes[n].boundA.xyz) + pad);
            if (outside) continue;
            uint leafObjects = nodes[n].link.y;
            if (leafObjects == 0u) {
                stack[top++] = nodes[n].link.x;
                stack[top++] = n + 1u;
                continue;
            }
            if (count + leafObjects > kTileListSize) {
                overflow = true;
                break;
            }
            for (uint i = 0u; i < leafObjects; ++i) s_tileObjects[count++] = nodes[n].link.x + i;
        }
    } else {
        for (uint i = 0u; i < frame.sizes.z && !overflow; ++i) {
            vec4 sphere = worldBoundSphere(i);
            if (sphereOutside(f, origin, sphere.xyz, sphere.w + pad)) continue;
            if (count == kTileListSize) overflow = true;
            else s_tileObjects[count++] = i;
        }
    }
    s_tileCount = overflow ? kTileListSize + 1u : count;
}

void main() {
    if (kTileCull && kTraversal == kTraversalRay) {
        // Every invocation reaches the barrier, those past the image's edge too.
        if (gl_LocalInvocationIndex == 0u) buildTileList(gl_WorkGroupID.xy * kTraceTileSize);
        memoryBarrierShared();
        barrier();
        g_useTileList = s_tileCount <= kTileListSize;
        g_tileListCount = s_tileCount;
    }
    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x >= frame.sizes.x || pixel.y >= frame.sizes.y) return;
    imageStore(traceImage, ivec2(pixel), tracePixel(pixel));
}
