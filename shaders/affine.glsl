// Affine maps as the GPU structs store them: three rows, xyz the linear part, w the translation.
#ifndef HART_AFFINE_GLSL
#define HART_AFFINE_GLSL

vec3 affineRows(vec4 row0, vec4 row1, vec4 row2, vec3 p) {
    return vec3(dot(row0.xyz, p) + row0.w, dot(row1.xyz, p) + row1.w, dot(row2.xyz, p) + row2.w);
}

#endif
