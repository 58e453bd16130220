#version 460
#extension GL_GOOGLE_include_directive : require
// The sphere tracer as a full-screen fragment shader: one ray per pixel.

#include "gpu_types.h"
#include "trace_pixel.glsl"

layout(location = 0) out vec4 outColor;

uint tileListObject(uint k) { return k; } // no tile lists in the fragment path
vec4 tileListSphere(uint k) { return vec4(0.0); }
bool gatherSharedTileList(vec3 origin, vec3 direction, float t, float tMax, float pad, inout float horizon) { return false; }

void main() {
    outColor = tracePixel(uvec2(gl_FragCoord.xy));
}
