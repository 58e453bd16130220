// The scene's objects and BVH nodes as every shader reads them: sceneObject(i, field) and
// bvhNode(n, field). Each is one buffer, seen through one descriptor where it fits one binding
// (maxStorageBufferRange: 128 MiB on lavapipe, 840 000 objects), and through up to
// kStorageChunksMax where it does not: chunk c covers records [c << bits, (c + 1) << bits), bits
// from the specialization constants below (app/render/storage_chunks.h chooses them).
// The two are two builds of each shader (shaders/CMakeLists.txt; HART_SPLIT_STORAGE defined: the
// split one), not one with a specialization constant, because lavapipe loads per lane from a
// descriptor array indexed nonuniformEXT even where the index folds to a constant, and a branch on
// a specialization constant around the two loads still cost unsplit scenes about 10% of a frame
// (docs/results.md, "A million objects"); the unsplit build reads exactly as before the split.
#ifndef HART_SCENE_STORAGE_GLSL
#define HART_SCENE_STORAGE_GLSL

#ifdef HART_SPLIT_STORAGE

layout(constant_id = kSpecObjectChunkBits) const uint kObjectChunkBits = 0u;
layout(constant_id = kSpecBvhNodeChunkBits) const uint kBvhNodeChunkBits = 0u;

layout(std430, set = 0, binding = kBindingObjects) readonly buffer ObjectBuffer { GpuObject records[]; } objectChunks[kStorageChunksMax];
layout(std430, set = 0, binding = kBindingBvhNodes) readonly buffer BvhBuffer { GpuBvhNode records[]; } bvhNodeChunks[kStorageChunksMax];

// Which descriptor holds record i, and where in it, for chunks of 2^bits records; bits 0: the
// buffer fits one descriptor (in this build the other buffer does not), which holds every record.
uint storageChunk(uint i, uint bits) { return bits == 0u ? 0u : i >> bits; }
uint storageChunkIndex(uint i, uint bits) { return bits == 0u ? i : i & ((1u << bits) - 1u); }

// Lanes of one SIMD group may read different chunks: nonuniformEXT says so (the entry points
// enable GL_EXT_nonuniform_qualifier in this build, as extensions come before any declaration).
#define sceneObject(i, f) objectChunks[nonuniformEXT(storageChunk((i), kObjectChunkBits))].records[storageChunkIndex((i), kObjectChunkBits)].f
#define bvhNode(n, f) bvhNodeChunks[nonuniformEXT(storageChunk((n), kBvhNodeChunkBits))].records[storageChunkIndex((n), kBvhNodeChunkBits)].f

#else

layout(std430, set = 0, binding = kBindingObjects) readonly buffer ObjectBuffer { GpuObject objects[]; };
layout(std430, set = 0, binding = kBindingBvhNodes) readonly buffer BvhBuffer { GpuBvhNode nodes[]; };

#define sceneObject(i, f) objects[i].f
#define bvhNode(n, f) nodes[n].f

#endif

#endif
