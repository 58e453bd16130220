#version 460
#extension GL_GOOGLE_include_directive : require
// The distance probe: evaluates a primitive's distance function, the very GLSL the renderer
// runs, at points the host chooses. Bound estimation and bound tests ask it instead of
// re-typing any SDF in C++.

#include "gpu_types.h"
#include "sdf_primitives.glsl"

layout(local_size_x = 64) in;

layout(push_constant) uniform ProbePush { ProbeParams probe; };
layout(std430, set = 0, binding = kBindingProbePoints) readonly buffer PointBuffer { vec4 points[]; };
layout(std430, set = 0, binding = kBindingProbeDistances) writeonly buffer DistanceBuffer { float distances[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= probe.count.x) return;
    distances[i] = primitiveDistance(probe.count.y, points[i].xyz, probe.params0, probe.params1);
}
