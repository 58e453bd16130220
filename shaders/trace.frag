#version 460
#extension GL_GOOGLE_include_directive : require
#ifdef HART_SPLIT_STORAGE
#extension GL_EXT_nonuniform_qualifier : require
#endif
#extension GL_EXT_control_flow_attributes : require
// The sphere tracer as a full-screen fragment shader: one ray per pixel.

#include "gpu_types.h"
#include "trace_pixel.glsl"

layout(location = 0) out vec4 outColor;

// No tile lists in the fragment path.
bool marchFromTileList(vec3 origin, vec3 direction, float hitEpsilon, float maxDistance, uint maxSteps, out MarchResult result) {
    result = MarchResult(0.0, 0u, 0u, kNoObject);
    return false;
}

void main() {
    outColor = tracePixel(uvec2(gl_FragCoord.xy));
}
