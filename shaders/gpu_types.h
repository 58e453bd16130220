// Every struct and constant that crosses the C++/GLSL boundary, defined once.
// C++ includes this with glm types; GLSL includes it with #extension GL_GOOGLE_include_directive.
// SSBO structs use only vec4/uvec4/scalars: a vec3 is 12 bytes in glm but 16-aligned in std430.
#ifndef HART_GPU_TYPES_H
#define HART_GPU_TYPES_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace hart::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using uint = std::uint32_t;
using vec3 = glm::vec3;
#define HART_CONST(type, name, value) inline constexpr type name = value
#else
#define HART_CONST(type, name, value) const type name = value
#endif

// Primitive type ids (GpuObject.info.x). Names, parameter lists and ranges live in app/primitive_table.cpp.
HART_CONST(uint, kPrimSphere, 0u);
HART_CONST(uint, kPrimBox, 1u);
HART_CONST(uint, kPrimRoundBox, 2u);
HART_CONST(uint, kPrimBoxFrame, 3u);
HART_CONST(uint, kPrimTorus, 4u);
HART_CONST(uint, kPrimLink, 5u);
HART_CONST(uint, kPrimCapsule, 6u);
HART_CONST(uint, kPrimCappedCylinder, 7u);
HART_CONST(uint, kPrimCone, 8u);
HART_CONST(uint, kPrimOctahedron, 9u);
HART_CONST(uint, kPrimPyramid, 10u);
HART_CONST(uint, kPrimHexPrism, 11u);
HART_CONST(uint, kPrimMandelbulb, 12u);
HART_CONST(uint, kPrimBevelBox, 13u);
HART_CONST(uint, kPrimCount, 14u);
// Not a primitive: a CSG group (GpuObject.info.x), whose distance is its post-order program of
// GpuCsgNode records, params0.x = the first record, params0.y = how many, params0.z = its pruning
// grid's first word plus one as the float's bits, or 0 (csg_eval.glsl); params1.xyz = the blend
// radii of its grid's operator slots (kCsgWordBlendShift), 0 where unused.
HART_CONST(uint, kPrimCsg, 15u);

// Not a type: a bit of kPrimitiveTypes (sdf_primitives.glsl) beside the types', set where a CSG
// leaf's frame is more than a translation (GpuCsgNode.toLeaf* not the identity, or a scale other
// than 1). Without it a leaf's point is the group's plus the translation column, the same floats
// the rows give there, in a quarter of the loads; kAllPrimitiveTypes has it, so any scene may come.
HART_CONST(uint, kCsgFramedLeaves, 16u);

// The power-8 Mandelbulb set lies within this radius, 2^(1/7) (proof in app/primitive_extent.cpp).
HART_CONST(float, kMandelbulbSetRadius, 1.1040895f);

// Early-out bound kinds (GpuObject.info.x, at kObjectBoundShift).
HART_CONST(uint, kBoundNone, 0u);
HART_CONST(uint, kBoundSphere, 1u);
HART_CONST(uint, kBoundBox, 2u);
// GpuObject.info.w and PixelCost.sdfWork count evaluation costs in steps / kEvaluationCostScale.
HART_CONST(uint, kEvaluationCostScale, 16u);

// Shading modes (specialization constant 0 of the trace fragment shader).
HART_CONST(uint, kShadingPaper, 0u);
HART_CONST(uint, kShadingLit, 1u);
HART_CONST(uint, kShadingSteps, 2u);

// --shading steps' colour ramp, defined once: x = log2(1 + steps) / kStepRampLog2Range clamped to
// [0, 1] (1023 steps and more are the last colour), then linear between the five stops, dark blue
// to red. shadeSteps (shading.glsl) colours pixels with it, stepRampColor (app/measure/color_legend.cpp)
// draws the colour bar of hart render --legend with it.
HART_CONST(float, kStepRampLog2Range, 10.0f);
HART_CONST(vec3, kStepRamp0, vec3(0.05f, 0.05f, 0.35f));
HART_CONST(vec3, kStepRamp1, vec3(0.0f, 0.55f, 0.9f));
HART_CONST(vec3, kStepRamp2, vec3(0.1f, 0.8f, 0.3f));
HART_CONST(vec3, kStepRamp3, vec3(0.95f, 0.85f, 0.1f));
HART_CONST(vec3, kStepRamp4, vec3(0.85f, 0.1f, 0.05f));

// No object (a miss), in PixelCost.objectIndex and the march's result.
HART_CONST(uint, kNoObject, 0xffffffffu);

// PixelCost.flags bits.
HART_CONST(uint, kCostHit, 1u);
HART_CONST(uint, kCostStepLimit, 2u);   // the march ran out of steps (counted as a miss)
HART_CONST(uint, kCostNonFinite, 4u);   // a distance came back NaN or infinite

// Descriptor bindings of the trace pipeline (set 0).
HART_CONST(uint, kBindingObjects, 0u);
HART_CONST(uint, kBindingPixelCosts, 1u);
HART_CONST(uint, kBindingBvhNodes, 2u);
HART_CONST(uint, kBindingTraceImage, 5u); // the compute path's output (storage image)
HART_CONST(uint, kBindingTileLists, 6u);  // the tiled path's per-patch object lists (GpuTileList)
HART_CONST(uint, kBindingObjectData, 9u); // the objects' parameters, colours and bounds (kObjectData*), vec4s
// Pixels per side of a compute-path workgroup.
HART_CONST(uint, kTraceTileSize, 8u);
// Pixels per side of the block one workgroup of the tiled path's trace pass serves
// (trace.comp): kTraceTileSize^2 invocations, several pixels each, whole patches.
HART_CONST(uint, kTiledBlockSize, 16u);
// Pixels per side of the patch one tile list serves (a quarter of a kTraceTileSize^2 tile).
HART_CONST(uint, kTileListPatchSize, 4u);
// Pixels per side of the tile (2x2 patches) one invocation of the tiled path's list pass
// (tile_lists.comp) lists, and its workgroup in tiles: 32 invocations, a whole SIMD group on most
// GPUs, four of lavapipe's; smaller groups than the 64 of the earlier per-patch pass, since a
// tile's invocation does four patches' work and the views that overflow many lists concentrate
// it in a few workgroups (docs/scaling-history.md, "The list pass per tile").
HART_CONST(uint, kTileListTileSize, 8u);
HART_CONST(uint, kTileListGroupWidth, 8u);
HART_CONST(uint, kTileListGroupHeight, 4u);
HART_CONST(uint, kBindingCsgNodes, 7u);  // every CSG group's program (GpuCsgNode), one array
HART_CONST(uint, kBindingCsgCells, 8u);  // every CSG group's pruning grid, one array of words
// A group's pruning grid (app/accel/csg_pruning.h) in the kBindingCsgCells words, from its first
// (the group's params0.z holds it plus one, as the float's bits; 0: the group has none): the grid's origin
// and its cells per unit along x, y, z as float bits, its cells along x, y, z, the margin by which
// it exceeds the group's box on every side (float bits; 0 in a split cell's grid), then
// kCsgCellWords per cell, x fastest: the first word of the cell's program (in post-order, as a
// group's program; words as below), its length, the primitive evaluations it makes and their
// summed cost (what the group's GpuObject.info says of the whole program). A cell of length 0 is
// empty: its first word is a lower bound of the group's distance in it, as float bits. A cell of
// length kCsgSplitCell is split: its first word is the first of kCsgSplit^3 finer cells over it,
// kCsgCellWords each, x fastest, without a header (where the point lies in the split cell says
// which), and not split again.
// A cell program's word holds a GpuCsgNode index in its low kCsgWordRecordBits bits and, above
// them, what the program loop needs of the record before the record itself: its kCsg* (info.x)
// and, for an operator stacked right first (info.w), kCsgWordSwapped (app/accel/csg_program.h,
// csgProgramWord): a load or two fewer per record at every step.
HART_CONST(uint, kCsgWordRecordBits, 24u);
HART_CONST(uint, kCsgWordRecordMask, 0xFFFFFFu);
HART_CONST(uint, kCsgWordOperatorMask, 3u);      // (word >> kCsgWordRecordBits) & this: kCsg*
HART_CONST(uint, kCsgWordSwapped, 0x4000000u);   // bit 26
// An operator's blend slot, (word >> kCsgWordBlendShift) & kCsgWordBlendMask (GpuCsgNode.info.y):
// 1 to kCsgBlendSlots, its k is the group's params1 x, y or z, the group's most used
// blend radii (app/accel/csg_pruning.h), with no load of its record; 0: its record's params0.x.
HART_CONST(uint, kCsgWordBlendShift, 27u);
HART_CONST(uint, kCsgWordBlendMask, 3u);
HART_CONST(uint, kCsgBlendSlots, 3u);
HART_CONST(uint, kCsgGridHeaderWords, 10u);
HART_CONST(uint, kCsgCellWords, 4u);
HART_CONST(uint, kCsgSplit, 4u);
HART_CONST(uint, kCsgSplitCell, 0xFFFFFFFFu);
// Descriptor bindings of the distance probe (set 0).
HART_CONST(uint, kBindingProbePoints, 0u);
HART_CONST(uint, kBindingProbeDistances, 1u);
// The scene probe keeps the trace pass's objects (0) and BVH nodes (2) and adds these.
HART_CONST(uint, kBindingScenePoints, 3u);
HART_CONST(uint, kBindingSceneDistances, 4u);

// One SDF instance, what every evaluation of it reads first: 64 bytes. worldToObject maps a world
// point into the primitive's frame: p_obj = mat3(rows) * p + translation column, with rotation
// and 1/scale folded in. The rest of the object, whose size depends on its type and on whether
// the scene has bounds, is in kBindingObjectData (below).
struct GpuObject {
    vec4 worldToObject0; // row 0: xyz, w = translation
    vec4 worldToObject1; // row 1
    vec4 worldToObject2; // row 2
    // x = primitive type (or kPrimCsg) in kObjectTypeMask, bound kind (kBound*) at
    // kObjectBoundShift, primitive evaluations one evaluation makes (1; a CSG group's leaves) from
    // kObjectEvaluationsShift; y = uniform scale as the float's bits (object-space distance * scale =
    // world distance); z = where its params0 is in its chunk's data (kObjectData*); w = the cost of
    // one evaluation of its SDF in 1/kEvaluationCostScale march steps (the counting pass's sdfWork;
    // see app/render/auto_bounds.h)
    uvec4 info;
};
HART_CONST(uint, kObjectTypeMask, 0x1Fu);
HART_CONST(uint, kObjectBoundShift, 5u);
HART_CONST(uint, kObjectBoundMask, 3u);
HART_CONST(uint, kObjectEvaluationsShift, 8u); // 2^24 - 1 at most, as a group's program records (packObjects)

// An object's data (kBindingObjectData, vec4s), about GpuObject.info.z, which holds params0:
// params0 and params1 (for the types that take more than four parameters: the bevel box and a
// group, app/accel/object_layout.cpp) at z and z + 1, its colour (rgb; w unused) at z - 1, and,
// where the scene has bounds, both object-space bounds at z - 4 to z - 2, whichever the early out
// uses: ray culling intersects the ray with both. In a scene with bounds every object has them,
// all zero where not computed; a scene without any (no early out, no culling, no BVH) stores none,
// but for a small scene's (kObjectDataSmallStride).
// Where the objects are split over descriptors (app/render/storage_chunks.h), the data of chunk
// c's objects is the data descriptor c's, and z counts from its start.
HART_CONST(uint, kObjectDataParams1, 1u);       // z + this
HART_CONST(uint, kObjectDataColorBefore, 1u);   // z - this
HART_CONST(uint, kObjectDataSphereBefore, 4u);  // bound sphere: centre xyz, radius w
HART_CONST(uint, kObjectDataBoxCentreBefore, 3u); // bound box centre xyz
HART_CONST(uint, kObjectDataBoxHalfBefore, 2u); // bound box half extents xyz

// CSG operators (GpuCsgNode.info.x; kCsgLeaf: a primitive). Each combines the two distances on top
// of the program's stack, left a and right b, with blend radius k >= 0 (0: the hard operator):
// d = s (min(s a, s b') - max(k - |a - b'|, 0)^2 / (4k)), s = 1 for union, -1 for intersection and
// subtraction, b' = -b for subtraction (left minus right), else b (docs/scene-format.md, Groups).
HART_CONST(uint, kCsgLeaf, 0u);
HART_CONST(uint, kCsgUnion, 1u);
HART_CONST(uint, kCsgIntersection, 2u);
HART_CONST(uint, kCsgSubtraction, 3u);
// Distances a CSG program holds at once; app/scene/csg.cpp refuses a group that needs more.
HART_CONST(uint, kCsgStackSize, 16u);

// One record of a CSG group's post-order program: a leaf pushes its primitive's distance, an
// operator pops two and pushes their combination. Coordinates are the group's own frame (the
// GpuObject's object space).
struct GpuCsgNode {
    vec4 toLeaf0;  // leaf: group frame -> primitive frame, rows as GpuObject.worldToObject*
    vec4 toLeaf1;
    vec4 toLeaf2;
    vec4 params0;  // leaf: as an object's params0; operator: x = blend radius k in the group's frame
    vec4 params1;  // leaf: as an object's params1
    vec4 color;    // leaf: rgb, w = scale (primitive distance * w = group-frame distance)
    uvec4 info;    // x = kCsg*, y = leaf primitive type, operator: its blend slot (kCsgWordBlendShift; 0 but
                   // in a pruning grid's records), z = leaf evaluation cost (as GpuObject.info.w),
                   // w = operator: 1 when its operands are stacked right first (the stack need is smaller)
};

// Specialization-constant ids, the one list both sides use: layout(constant_id = kSpec*) in the
// shaders, vk::SpecializationMapEntry{.constantID = gpu::kSpec*} in render/trace_pipeline.cpp and
// render/scene_probe.cpp.
HART_CONST(uint, kSpecShading, 0u);    // trace_pixel.glsl kShading: kShading*
HART_CONST(uint, kSpecRecordCost, 1u); // trace_pixel.glsl kRecordCost: write a PixelCost per pixel
HART_CONST(uint, kSpecTraversal, 2u);  // scene_query.glsl kTraversal: kTraversal*
HART_CONST(uint, kSpecBvhKind, 3u);    // bvh_traversal.glsl kBvhKind: kBvh*
HART_CONST(uint, kSpecTileCull, 4u);   // trace.comp kTileCull: read the tiled path's lists
HART_CONST(uint, kSpecTrivialPass, 5u); // trace_pixel.glsl kTrivialPass: kTrivial*
HART_CONST(uint, kSpecPrimitiveTypes, 6u); // sdf_primitives.glsl kPrimitiveTypes: the scene's types, bit per kPrim*
HART_CONST(uint, kSpecSmallObjectCount, 7u); // scene_distance.glsl kSmallObjectCount: the count of a small scene, else 0
HART_CONST(uint, kSpecObjectChunkBits, 8u);  // scene_storage.glsl: log2 of the objects one descriptor of kBindingObjects holds, 0: one holds all
HART_CONST(uint, kSpecBvhNodeChunkBits, 9u); // scene_storage.glsl: the same for kBindingBvhNodes

// Descriptors of kBindingObjects and of kBindingBvhNodes (each an array over one buffer), so that
// the format's 2 000 000 objects fit devices whose maxStorageBufferRange is 128 MiB (lavapipe).
HART_CONST(uint, kStorageChunksMax, 8u);

// A scene of at most this many objects gets trace pipelines that know its object count
// (kSmallObjectCount), so that loops over its objects unroll and index them by constants.
HART_CONST(uint, kSmallSceneObjectsMax, 4u);
// Such a scene lays every object's data at one stride, bounds and two parameter vectors whatever
// its type (app/accel/object_layout.cpp), so that those pipelines find object i's params0 at the
// constant i * kObjectDataSmallStride + kObjectDataSmallParams0 and load it by a constant index.
HART_CONST(uint, kObjectDataSmallStride, 6u);
HART_CONST(uint, kObjectDataSmallParams0, 4u);

// kPrimitiveTypes where any type may come (the scene probe serves every scene): every bit set.
HART_CONST(uint, kAllPrimitiveTypes, 0xFFFFFFFFu);

// The trace pipeline's trivial passes, hart bench's floor: a pass of a frame's size on its path
// that traces nothing, so a report shows what the device costs beside what hart's tracing adds.
HART_CONST(uint, kTrivialNone, 0u);     // the sphere tracer
HART_CONST(uint, kTrivialConstant, 1u); // every pixel the background colour
HART_CONST(uint, kTrivialRays, 2u);     // every pixel its camera ray's direction as a colour: ray generation alone

// BVH node bound kinds (kBvhNone: no BVH).
HART_CONST(uint, kBvhNone, 0u);
HART_CONST(uint, kBvhSphere, 1u);
HART_CONST(uint, kBvhBox, 2u);

// How the scene distance is queried (specialization constant of every scene-distance shader).
HART_CONST(uint, kTraversalLinear, 0u);  // every object at every step (brute force)
HART_CONST(uint, kTraversalPaper, 1u);   // the paper's BVH: node distance outside, both children inside
HART_CONST(uint, kTraversalPruned, 2u);  // the paper's query with nearest-first branch and bound
HART_CONST(uint, kTraversalNearest, 3u); // branch and bound down to the leaves' bounds
HART_CONST(uint, kTraversalRay, 4u);     // ray-versus-bound intervals; only objects whose interval holds t
// Object intervals one ray keeps at once (ray culling); more are gathered again further along the ray.
HART_CONST(uint, kRayCullListSize, 16u);
// Objects the tiled compute path's list pass can list for one kTileListPatchSize^2 patch of pixels;
// a patch whose frustum touches more falls back to each ray's own traversal.
HART_CONST(uint, kTileListSize, 128u);
// What the tiled path's list pass (tile_lists.comp) found for one 4x4 patch of pixels: every
// object whose world bounding sphere, grown by the ray's pad, touches the patch's frustum.
struct GpuTileList {
    uvec4 header;                   // x = object count (kTileListSize + 1: overflowed), y = BVH nodes
                                    // and z = bounds the list pass tested (for the cost counters)
    uint objects[kTileListSize];    // object indices
    vec4 spheres[kTileListSize];    // each object's world bounding sphere, grown (see tile_lists.comp)
};

// Deepest BVH the traversal stack holds (the builder's trees are far shallower).
HART_CONST(uint, kBvhMaxDepth, 64u);

// One node of the flattened BVH, in depth-first order: an interior node's left child is the next
// node, its right child is link.x; a leaf covers objects [link.x, link.x + link.y) of the object
// buffer, which the renderer uploads in BVH leaf order. link.z is the index of the first node
// after this node's subtree (nodes.size() for the last), for traversals that skip a subtree.
struct GpuBvhNode {
    vec4 boundA;   // sphere: centre xyz, radius w; box: min xyz
    vec4 boundB;   // box: max xyz
    uvec4 link;    // x = right child or first object, y = object count (0: interior), z = skip, w = 0
};

// Per-frame constants, sent as push constants (<= 128 bytes, Vulkan's guaranteed minimum).
struct FrameParams {
    vec4 cameraOrigin;  // xyz, w = tan(fovY / 2)
    vec4 cameraRight;   // xyz unit, w = width / height
    vec4 cameraUp;      // xyz unit
    vec4 cameraForward; // xyz: the view direction at the camera's focal length (the paper's F as given)
    vec4 background;    // rgb
    vec4 march;         // x = hit epsilon, y = max distance, z = early-out bound threshold, w = over-relaxation
    uvec4 sizes;        // x = width, y = height, z = object count, w = max steps
    uvec4 band;         // the compute paths' band of rows, [x, y) (they trace the image in bands
                        // whose tile lists fit one buffer); zw unused
};

// What one pixel's march cost, written only by the cost-recording pipeline variant.
struct PixelCost {
    uint steps;        // march iterations
    uint sdfEvals;     // primitive distance evaluations during the march
    uint boundEvals;   // bounding-volume distance evaluations during the march
    uint nodesVisited; // BVH nodes visited during the march
    uint flags;        // kCost* bits
    uint objectIndex;  // object hit, or 0xffffffff
    uint sdfWork;      // sum of the evaluated objects' info.w: SDF cost in steps / kEvaluationCostScale
    uint reserved;     // pads to 32 bytes
};

// Push constants of the distance probe: which primitive, with which packed parameters.
struct ProbeParams {
    vec4 params0;  // as an object's params0 (kObjectData*)
    vec4 params1;
    uvec4 count;   // x = point count, y = primitive type
};

// Push constants of the scene probe.
struct SceneProbeParams {
    uvec4 counts;  // x = point count, y = object count
    vec4 march;    // z = early-out bound threshold, as FrameParams.march
};

#ifdef __cplusplus
static_assert(sizeof(ProbeParams) == 48);
static_assert(sizeof(SceneProbeParams) == 32);
static_assert(sizeof(GpuObject) == 64);
static_assert(offsetof(GpuObject, info) == 48);
static_assert(sizeof(FrameParams) == 128); // Vulkan's guaranteed maxPushConstantsSize
static_assert(sizeof(GpuTileList) == 16 + 20 * kTileListSize);
static_assert(kTiledBlockSize % kTileListPatchSize == 0, "a tiled trace block holds whole patches");
static_assert(kTileListTileSize == 2 * kTileListPatchSize, "the list pass lists 2x2 patches per invocation");
static_assert(kTraceTileSize % kTileListTileSize == 0, "a band of whole trace workgroups holds whole list-pass tiles");
static_assert(offsetof(FrameParams, march) == 80);
static_assert(offsetof(FrameParams, sizes) == 96);
static_assert(sizeof(PixelCost) == 32);
static_assert(sizeof(GpuBvhNode) == 48);
static_assert(sizeof(GpuCsgNode) == 112);
static_assert(offsetof(GpuBvhNode, link) == 32);
static_assert(offsetof(PixelCost, flags) == 16);
} // namespace hart::gpu
#endif
#undef HART_CONST
#endif
