// The scene's objects and BVH nodes as every shader reads them: sceneObject(i, field) (GpuObject)
// and the object* accessors below (its type, scale, parameters, colour and bounds), and
// bvhNode(n, field). The objects' records, their data and the nodes are each one buffer, seen through one descriptor where it fits one binding
// (maxStorageBufferRange: 128 MiB on lavapipe, 840 000 objects), and through up to
// kStorageChunksMax where it does not: chunk c covers records [c << bits, (c + 1) << bits), bits
// from the specialization constants below (app/render/storage_chunks.h chooses them), and the
// data descriptor c holds the data of chunk c's objects.
// The two are two builds of each shader (shaders/CMakeLists.txt; HART_SPLIT_STORAGE defined: the
// split one), not one with a specialization constant, because lavapipe loads per lane from a
// descriptor array indexed nonuniformEXT even where the index folds to a constant, and a branch on
// a specialization constant around the two loads still cost unsplit scenes about 10% of a frame
// (docs/results.md, "A million objects"); the unsplit build reads exactly as before the split.
#ifndef HART_SCENE_STORAGE_GLSL
#define HART_SCENE_STORAGE_GLSL

// The scene's object count when it has at most kSmallSceneObjectsMax objects, else 0 (then
// frame.sizes.z says). Why it matters: lavapipe loads a storage buffer with one scalar load only
// where the index is a constant or a push constant; an index that merely is the same in every lane
// (a loop counter, or a word loaded from the buffer) costs a load per lane and per float, about
// 7 ms per object per 600x600 frame for one object's bounds. With the count known, the loops over
// objects unroll to constant indices (scene_distance.glsl), and the objects' data lies at constant
// places (objectDataAt).
layout(constant_id = kSpecSmallObjectCount) const uint kSmallObjectCount = 0u;

#ifdef HART_SPLIT_STORAGE

layout(constant_id = kSpecObjectChunkBits) const uint kObjectChunkBits = 0u;
layout(constant_id = kSpecBvhNodeChunkBits) const uint kBvhNodeChunkBits = 0u;

layout(std430, set = 0, binding = kBindingObjects) readonly buffer ObjectBuffer { GpuObject records[]; } objectChunks[kStorageChunksMax];
layout(std430, set = 0, binding = kBindingBvhNodes) readonly buffer BvhBuffer { GpuBvhNode records[]; } bvhNodeChunks[kStorageChunksMax];
layout(std430, set = 0, binding = kBindingObjectData) readonly buffer ObjectDataBuffer { vec4 vectors[]; } objectDataChunks[kStorageChunksMax];

// Which descriptor holds record i, and where in it, for chunks of 2^bits records; bits 0: the
// buffer fits one descriptor (in this build the other buffer does not), which holds every record.
uint storageChunk(uint i, uint bits) { return bits == 0u ? 0u : i >> bits; }
uint storageChunkIndex(uint i, uint bits) { return bits == 0u ? i : i & ((1u << bits) - 1u); }

// Lanes of one SIMD group may read different chunks: nonuniformEXT says so (the entry points
// enable GL_EXT_nonuniform_qualifier in this build, as extensions come before any declaration).
#define sceneObject(i, f) objectChunks[nonuniformEXT(storageChunk((i), kObjectChunkBits))].records[storageChunkIndex((i), kObjectChunkBits)].f
#define bvhNode(n, f) bvhNodeChunks[nonuniformEXT(storageChunk((n), kBvhNodeChunkBits))].records[storageChunkIndex((n), kBvhNodeChunkBits)].f
// Vector k of object i's chunk's data.
#define objectData(i, k) objectDataChunks[nonuniformEXT(storageChunk((i), kObjectChunkBits))].vectors[k]

#else

layout(std430, set = 0, binding = kBindingObjects) readonly buffer ObjectBuffer { GpuObject objects[]; };
layout(std430, set = 0, binding = kBindingBvhNodes) readonly buffer BvhBuffer { GpuBvhNode nodes[]; };
layout(std430, set = 0, binding = kBindingObjectData) readonly buffer ObjectDataBuffer { vec4 objectDataVectors[]; };

#define sceneObject(i, f) objects[i].f
#define bvhNode(n, f) nodes[n].f
#define objectData(i, k) objectDataVectors[k]

#endif

// Where object i's params0 is in its chunk's data: its record says, and a small scene's is a constant.
uint objectDataAt(uint i) { return kSmallObjectCount > 0u ? i * kObjectDataSmallStride + kObjectDataSmallParams0 : sceneObject(i, info).z; }

// Object i's fields (gpu_types.h, GpuObject and kObjectData*).
uint objectType(uint i) { return sceneObject(i, info).x & kObjectTypeMask; }
uint objectBoundKind(uint i) { return (sceneObject(i, info).x >> kObjectBoundShift) & kObjectBoundMask; }
uint objectEvaluations(uint i) { return sceneObject(i, info).x >> kObjectEvaluationsShift; }
float objectScale(uint i) { return uintBitsToFloat(sceneObject(i, info).y); }
uint objectCost(uint i) { return sceneObject(i, info).w; }
vec4 objectParams0(uint i) { return objectData(i, objectDataAt(i)); }
vec4 objectParams1(uint i) { return objectData(i, objectDataAt(i) + kObjectDataParams1); }
vec3 objectOwnColor(uint i) { return objectData(i, objectDataAt(i) - kObjectDataColorBefore).rgb; }
vec4 objectBoundSphere(uint i) { return objectData(i, objectDataAt(i) - kObjectDataSphereBefore); }
vec3 objectBoundBoxCentre(uint i) { return objectData(i, objectDataAt(i) - kObjectDataBoxCentreBefore).xyz; }
vec3 objectBoundBoxHalf(uint i) { return objectData(i, objectDataAt(i) - kObjectDataBoxHalfBefore).xyz; }

#endif
