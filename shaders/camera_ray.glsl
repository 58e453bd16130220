// Primary rays with the paper's camera: forward is NOT normalized, so its length narrows the
// effective field of view (|F| = 1.075 for the paper's F gives about 85.7 degrees, not 90).
#ifndef HART_CAMERA_RAY_GLSL
#define HART_CAMERA_RAY_GLSL

// pixelCentre: (px + 0.5, py + 0.5) with py = 0 at the top of the image.
vec3 cameraRayDirection(FrameParams frame, vec2 pixelCentre) {
    float tanHalfFov = frame.cameraOrigin.w;
    float aspect = frame.cameraRight.w;
    vec2 size = vec2(frame.sizes.xy);
    float cx = (2.0 * pixelCentre.x / size.x - 1.0) * tanHalfFov * aspect;
    float cy = (1.0 - 2.0 * pixelCentre.y / size.y) * tanHalfFov;
    return normalize(cx * frame.cameraRight.xyz + cy * frame.cameraUp.xyz + frame.cameraForward.xyz);
}

#endif
