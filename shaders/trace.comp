#version 460
#extension GL_GOOGLE_include_directive : require
// The sphere tracer as a compute shader: kTraceTileSize^2 pixels per workgroup, written to a
// storage image. The same pixel code as the fragment path (trace_pixel.glsl); on GPUs with few
// units that run fragment shaders (data-centre parts) this path can use the whole chip.

#include "gpu_types.h"
#include "trace_pixel.glsl"

layout(local_size_x = kTraceTileSize, local_size_y = kTraceTileSize) in;

layout(set = 0, binding = kBindingTraceImage, rgba8) uniform writeonly image2D traceImage;

void main() {
    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x >= frame.sizes.x || pixel.y >= frame.sizes.y) return;
    imageStore(traceImage, ivec2(pixel), tracePixel(pixel));
}
