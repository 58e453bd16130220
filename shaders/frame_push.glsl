// The per-frame constants (FrameParams) as push constants: the trace shaders and the tiled path's
// list pass see the same ones.
#ifndef HART_FRAME_PUSH_GLSL
#define HART_FRAME_PUSH_GLSL

layout(push_constant) uniform FramePush { FrameParams frame; };

#endif
