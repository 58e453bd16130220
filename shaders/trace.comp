#version 460
#extension GL_GOOGLE_include_directive : require
#ifdef HART_SPLIT_STORAGE
#extension GL_EXT_nonuniform_qualifier : require
#endif
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_vote : require
// The sphere tracer as a compute shader, written to a storage image, one band of rows per
// dispatch (FrameParams.band). The same pixel code as the fragment path (trace_pixel.glsl); on
// GPUs with few units that run fragment shaders (data-centre parts) this path can use the whole
// chip. Untiled, one invocation per pixel, kTraceTileSize^2 pixels per workgroup.
//
// The tiled variant (kTileCull, with ray culling) marches each ray through the objects of the
// list that tile_lists.comp built for its 4x4 patch of pixels (list_march.glsl), each object with
// a world bounding sphere, so that a ray rejects most entries without reading the object's own
// bounds. A workgroup serves a kTiledBlockSize^2 block, several pixels per invocation (traceTiled).

#include "gpu_types.h"
#include "trace_pixel.glsl"
#include "tile_lists.glsl"
#include "list_march.glsl"

layout(local_size_x = kTraceTileSize, local_size_y = kTraceTileSize) in;

layout(constant_id = kSpecTileCull) const bool kTileCull = false;

layout(set = 0, binding = kBindingTraceImage, rgba8) uniform writeonly image2D traceImage;
layout(std430, set = 0, binding = kBindingTileLists) readonly buffer TileListBuffer { GpuTileList tileLists[]; };

uint tileListObject(uint k) { return tileLists[g_tileList].objects[k]; }
vec4 tileListSphere(uint k) { return tileLists[g_tileList].spheres[k]; }

// Points the tile-list accessors at pixel's list; the list pass's work lands on the first pixel
// of its 8x8 tile (only the tile's first patch's header counts it), so that per-frame sums stay true.
void useTileList(uvec2 pixel) {
    g_tileList = tileListIndex(pixel);
    uvec4 header = tileLists[g_tileList].header;
    g_useTileList = header.x <= kTileListSize;
    g_tileListCount = header.x;
    if (kRecordCost && pixel % kTileListPatchSize == uvec2(0u)) {
        g_nodesVisited += header.y;
        g_boundEvals += header.z;
    }
}

// Pixel k of this workgroup's block, patch by patch (each patch's 16 pixels row by row).
uvec2 blockPixel(uint k) {
    const uint patchPixels = kTileListPatchSize * kTileListPatchSize;
    const uint patchesPerRow = kTiledBlockSize / kTileListPatchSize;
    uint patchIndex = k / patchPixels, inPatch = k % patchPixels;
    uvec2 patchCorner = uvec2(patchIndex % patchesPerRow, patchIndex / patchesPerRow) * kTileListPatchSize;
    return gl_WorkGroupID.xy * kTiledBlockSize + uvec2(0u, frame.band.x) + patchCorner
         + uvec2(inPatch % kTileListPatchSize, inPatch / kTileListPatchSize);
}

// One pixel from its patch's list, its counters from zero (an invocation traces several).
void traceListedPixel(uvec2 pixel) {
    g_sdfEvals = 0u;
    g_sdfWork = 0u;
    g_boundEvals = 0u;
    g_nodesVisited = 0u;
    useTileList(pixel);
    imageStore(traceImage, ivec2(pixel), tracePixel(pixel));
}

// The tiled path: the block's pixels in order, a workgroup's worth at a time, so that the lanes of
// a SIMD group (consecutive invocations: 8 on lavapipe, 32 on most GPUs) trace neighbouring rays
// of one or two patches, which share their lists and mostly their objects. Measured against one
// invocation per pixel of an 8x8 tile, whose 8-lane groups are rows of 8 pixels across two patches:
// 0.84-0.98 of its time on lavapipe, the same image and counters (docs/scaling-history.md).
void traceTiled() {
    const uint invocations = kTraceTileSize * kTraceTileSize;
    const uint blockPixels = kTiledBlockSize * kTiledBlockSize;
    for (uint k = gl_LocalInvocationIndex; k < blockPixels; k += invocations) {
        uvec2 pixel = blockPixel(k);
        if (pixel.x < frame.sizes.x && pixel.y < bandEnd()) traceListedPixel(pixel);
    }
}

void main() {
    if (kTileCull && kTraversal == kTraversalRay) {
        traceTiled();
        return;
    }
    uvec2 pixel = gl_GlobalInvocationID.xy + uvec2(0u, frame.band.x);
    if (pixel.x >= frame.sizes.x || pixel.y >= bandEnd()) return;
    imageStore(traceImage, ivec2(pixel), tracePixel(pixel));
}
