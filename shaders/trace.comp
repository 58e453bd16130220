#version 460
#extension GL_GOOGLE_include_directive : require
// The sphere tracer as a compute shader: kTraceTileSize^2 pixels per workgroup, written to a
// storage image, one band of rows per dispatch (FrameParams.band). The same pixel code as the
// fragment path (trace_pixel.glsl); on GPUs with few units that run fragment shaders
// (data-centre parts) this path can use the whole chip.
//
// The tiled variant (kTileCull, with ray culling) gathers each ray's objects from the list that
// tile_lists.comp built for its 4x4 patch of pixels, each object with a world bounding sphere,
// so that a ray rejects most entries without reading the object's own bounds.

#include "gpu_types.h"
#include "trace_pixel.glsl"
#include "tile_lists.glsl"

layout(local_size_x = kTraceTileSize, local_size_y = kTraceTileSize) in;

layout(constant_id = 4) const bool kTileCull = false;

layout(set = 0, binding = kBindingTraceImage, rgba8) uniform writeonly image2D traceImage;
layout(std430, set = 0, binding = kBindingTileLists) readonly buffer TileListBuffer { GpuTileList tileLists[]; };

uint g_tileList = 0u; // this pixel's list
uint tileListObject(uint k) { return tileLists[g_tileList].objects[k]; }
vec4 tileListSphere(uint k) { return tileLists[g_tileList].spheres[k]; }

void main() {
    uvec2 pixel = gl_GlobalInvocationID.xy + uvec2(0u, frame.band.x);
    if (pixel.x >= frame.sizes.x || pixel.y >= bandEnd()) return;
    if (kTileCull && kTraversal == kTraversalRay) {
        g_tileList = tileListIndex(pixel);
        uvec4 header = tileLists[g_tileList].header;
        g_useTileList = header.x <= kTileListSize;
        g_tileListCount = header.x;
        // The list pass's work lands on its patch's first pixel, so per-frame sums stay true.
        if (kRecordCost && pixel % kTileListPatchSize == uvec2(0u)) {
            g_nodesVisited += header.y;
            g_boundEvals += header.z;
        }
    }
    imageStore(traceImage, ivec2(pixel), tracePixel(pixel));
}
