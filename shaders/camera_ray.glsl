// Primary rays of a pinhole camera: through the image plane at cameraForward (the view direction
// at the focal length, render/camera.cpp), whose half-height is tan(fov_y / 2). With focal length
// 1 the image spans fov_y; the paper's cameras have focal length |F| = 1.078, about 85.7 degrees.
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
