// CSG groups: the one evaluator of a group's tree, shared by every path (the march, the tiled
// path's list march, normals, colours and the scene probe). The host flattens each group into a
// post-order program of GpuCsgNode records (app/accel/csg_program.cpp): no recursion here, a
// stack of kCsgStackSize distances, which the host has checked the program fits. A group with a
// pruning grid (app/accel/csg_pruning.h) runs, inside the grid, its point's cell's program: a list
// of record words (gpu_types.h, kCsgWord*) that equals the whole program in that cell.
#ifndef HART_CSG_EVAL_GLSL
#define HART_CSG_EVAL_GLSL

#include "affine.glsl"
#include "sdf_primitives.glsl"

layout(std430, set = 0, binding = kBindingCsgNodes) readonly buffer CsgNodeBuffer { GpuCsgNode csgNodes[]; };
layout(std430, set = 0, binding = kBindingCsgCells) readonly buffer CsgCellBuffer { uint csgCells[]; };

// The records a group runs at a point: [first, first + count) of csgNodes, or, indexed, the
// record words csgCells[first, first + count); its primitive evaluations and their cost.
struct CsgProgram {
    uint first;
    uint count;
    bool indexed;
    uint evaluations;
    uint work;
    float emptyDistance; // indexed with no records: an empty cell, and this the group's distance bound at the point
    vec3 blendSlots;     // the k of the operators' blend slots 1 to kCsgBlendSlots (the group's params1)
};

// A group's pruning grid as its header gives it (gpu_types.h): read once per evaluation, or, in
// the timed frames, once per ray where a march has one object (ray_cull.glsl,
// marchCulledOneObject), since a step in an empty cell does little else. (A counting pass's
// evaluation counts read it again per step: objectEvaluationsAt.)
struct CsgGrid {
    uint base;    // its first word; kCsgNoGrid: the group has none
    vec3 origin;
    vec3 perUnit; // cells per unit along x, y, z
    uvec3 dims;   // cells along x, y, z
};
const uint kCsgNoGrid = 0xFFFFFFFFu;
CsgGrid csgNoGrid() { return CsgGrid(kCsgNoGrid, vec3(0.0), vec3(0.0), uvec3(0u)); }

// The grid of the group whose params0 (objectParams0) is a.
CsgGrid csgGridOf(vec4 a) {
    uint grid = floatBitsToUint(a.z); // its first word plus one, as bits (app/accel/scene_gpu.cpp)
    if (grid == 0u) return csgNoGrid();
    uint base = grid - 1u;
    return CsgGrid(base, uintBitsToFloat(uvec3(csgCells[base], csgCells[base + 1u], csgCells[base + 2u])),
                   uintBitsToFloat(uvec3(csgCells[base + 3u], csgCells[base + 4u], csgCells[base + 5u])),
                   uvec3(csgCells[base + 6u], csgCells[base + 7u], csgCells[base + 8u]));
}

// The program of the group whose params0 and params1 are a and b and whose grid is
// given, at q in its frame: its pruning grid's cell's, or outside the grid (and for a group
// without one) the whole program, whose evaluations and work are whole (objectEvaluations, objectCost). In
// an empty cell no surface lies within the cell's bound of any of its points, so none lies within
// that bound plus the way to the cell's wall.
CsgProgram csgProgramIn(CsgGrid grid, vec4 a, vec4 b, vec3 q, uvec2 whole) {
    CsgProgram program = CsgProgram(uint(a.x), uint(a.y), false, whole.x, whole.y, 0.0, b.xyz);
    if (grid.base == kCsgNoGrid) return program;
    vec3 u = (q - grid.origin) * grid.perUnit;
    vec3 cell = floor(u);
    // Written so that NaN falls outside too (and gets the whole program).
    if (!(all(greaterThanEqual(cell, vec3(0.0))) && all(lessThan(cell, vec3(grid.dims))))) {
        if (!all(lessThan(abs(q), vec3(3.0e38)))) return program;
        // Outside the grid: no surface lies nearer than the group's box, the grid's less its margin.
        vec3 halfSize = 0.5 * vec3(grid.dims) / grid.perUnit;
        float margin = uintBitsToFloat(csgCells[grid.base + 9u]);
        program = CsgProgram(0u, 0u, true, 0u, 0u, sdBox(q - (grid.origin + halfSize), halfSize - margin), b.xyz);
        return program;
    }
    uvec3 c = uvec3(cell);
    uint entry = grid.base + kCsgGridHeaderWords + kCsgCellWords * (c.x + grid.dims.x * (c.y + grid.dims.y * c.z));
    vec3 low = cell, size = vec3(1.0); // the cell, in units of the grid's cells
    if (csgCells[entry + 1u] == kCsgSplitCell) {
        // A split cell's finer cells, kCsgSplit^3 of them without a header: where q lies in the
        // cell says which (u - cell is exact, and so is its product with kCsgSplit: below it).
        vec3 fine = floor((u - cell) * float(kCsgSplit));
        uvec3 f = uvec3(fine);
        entry = csgCells[entry] + kCsgCellWords * (f.x + kCsgSplit * (f.y + kCsgSplit * f.z));
        size = vec3(1.0 / float(kCsgSplit));
        low = cell + fine * size;
    }
    program = CsgProgram(csgCells[entry], csgCells[entry + 1u], true, csgCells[entry + 2u], csgCells[entry + 3u], 0.0, b.xyz);
    if (program.count == 0u) {
        vec3 toLow = (u - low) / grid.perUnit, toHigh = (low + size - u) / grid.perUnit;
        vec3 toWall = max(min(toLow, toHigh), vec3(0.0));
        program.emptyDistance = uintBitsToFloat(program.first) + min(toWall.x, min(toWall.y, toWall.z));
    }
    return program;
}

CsgProgram csgProgramAt(vec4 a, vec4 b, vec3 q, uvec2 whole) { return csgProgramIn(csgGridOf(a), a, b, q, whole); }

// For a colour: the cell program, or the whole one in an empty cell (only a march that does not
// stop at a surface gets there).
CsgProgram csgColorProgramAt(vec4 a, vec4 b, vec3 q) {
    CsgProgram program = csgProgramAt(a, b, q, uvec2(0u));
    if (program.indexed && program.count == 0u) return CsgProgram(uint(a.x), uint(a.y), false, 0u, 0u, 0.0, b.xyz);
    return program;
}

// The program's i-th word (gpu_types.h, kCsgWord*): a cell's holds it; the whole program's records
// lie in order, and their word is made from the record.
uint csgWord(CsgProgram program, uint i) {
    if (program.indexed) return csgCells[program.first + i];
    uint n = program.first + i;
    return n | (csgNodes[n].info.x << kCsgWordRecordBits) | (csgNodes[n].info.w != 0u ? kCsgWordSwapped : 0u);
}
uint csgWordRecord(uint word) { return word & kCsgWordRecordMask; }
uint csgWordOperator(uint word) { return (word >> kCsgWordRecordBits) & kCsgWordOperatorMask; }
bool csgWordSwapped(uint word) { return (word & kCsgWordSwapped) != 0u; }

// The blend radius of the operator whose word and record are given: its slot's, with no load,
// or its record's (a branch, not a select, so that a SIMD group whose lanes all have slots skips
// the load).
float csgOperatorBlend(CsgProgram program, uint word, uint n) {
    uint slot = (word >> kCsgWordBlendShift) & kCsgWordBlendMask;
    float k;
    if (slot == 0u) k = csgNodes[n].params0.x;
    else k = slot == 1u ? program.blendSlots.x : slot == 2u ? program.blendSlots.y : program.blendSlots.z;
    return k;
}

// max(k - |a - b|, 0)^2 / (4k): how far the quadratic smooth minimum lies below the hard one (at
// most k / 4, where a = b); 0 for the hard operator, k = 0.
float csgBlendKernel(float a, float b, float k) {
    if (k <= 0.0) return 0.0;
    float h = max(k - abs(a - b), 0.0);
    return h * h * 0.25 / k;
}

// The operator's distance from its left (a) and right (b) operands: gpu_types.h, kCsg*.
float csgCombine(uint op, float a, float b, float k) {
    if (op == kCsgSubtraction) b = -b;
    float s = op == kCsgUnion ? 1.0 : -1.0;
    return s * (min(s * a, s * b) - csgBlendKernel(a, b, k));
}

// The weight of the right operand's colour in the operator's: 0 where the left operand decides
// the distance, 1 where the right does, and across the blend region the quadratic ramp h^2 / 2
// from the losing side, h = max(k - |a - b'|, 0) / k (the blend LipschitzPruning shades with).
float csgRightWeight(uint op, float a, float b, float k) {
    if (op == kCsgSubtraction) b = -b;
    float s = op == kCsgUnion ? 1.0 : -1.0;
    float x = s * a, y = s * b;
    float h = k > 0.0 ? max(k - abs(x - y), 0.0) / k : 0.0;
    float m = 0.5 * h * h;
    return x < y ? m : 1.0 - m;
}

float csgLeafDistance(uint n, vec3 p) {
    // Without kCsgFramedLeaves (gpu_types.h) every leaf is only translated: identity rows, scale 1.
    bool framed = scenePrimitiveType(kCsgFramedLeaves);
    vec3 q = framed ? affineRows(csgNodes[n].toLeaf0, csgNodes[n].toLeaf1, csgNodes[n].toLeaf2, p)
                    : p + vec3(csgNodes[n].toLeaf0.w, csgNodes[n].toLeaf1.w, csgNodes[n].toLeaf2.w);
    float d = primitiveDistance(csgNodes[n].info.y, q, csgNodes[n].params0, csgNodes[n].params1);
    return framed ? d * csgNodes[n].color.w : d;
}

// The group's distance at p (in the group's frame). The stack's top two distances are kept in
// registers and only those below them in the array: a chain of operators each with a leaf for its
// right operand (an n-ary union's program) never indexes the array, where indexing it by a depth
// that differs from lane to lane costs every lane a load or a store of its own.
float csgDistance(CsgProgram program, vec3 p) {
    if (program.indexed && program.count == 0u) return program.emptyDistance;
    float below[kCsgStackSize];
    float top = 0.0, second = 0.0;
    uint depth = 0u;
    for (uint i = 0u; i < program.count; ++i) {
        uint word = csgWord(program, i);
        uint n = csgWordRecord(word), op = csgWordOperator(word);
        if (op == kCsgLeaf) {
            if (depth >= 2u) below[depth - 2u] = second;
            second = top;
            top = csgLeafDistance(n, p);
            ++depth;
            continue;
        }
        bool swapped = csgWordSwapped(word);
        top = csgCombine(op, swapped ? top : second, swapped ? second : top, csgOperatorBlend(program, word, n));
        --depth;
        if (depth >= 2u) second = below[depth - 2u];
    }
    return top;
}

// The group's colour at p: each leaf's colour, blended at each operator by csgRightWeight. Run
// once per hit pixel.
vec3 csgColor(CsgProgram program, vec3 p) {
    float stack[kCsgStackSize];
    vec3 colors[kCsgStackSize];
    uint top = 0u;
    for (uint i = 0u; i < program.count; ++i) {
        uint word = csgWord(program, i);
        uint n = csgWordRecord(word), op = csgWordOperator(word);
        if (op == kCsgLeaf) {
            stack[top] = csgLeafDistance(n, p);
            colors[top] = csgNodes[n].color.rgb;
            ++top;
            continue;
        }
        --top;
        float a = stack[top - 1u], b = stack[top];
        vec3 ca = colors[top - 1u], cb = colors[top];
        if (csgWordSwapped(word)) {
            float swap = a; a = b; b = swap;
            vec3 swapColor = ca; ca = cb; cb = swapColor;
        }
        float k = csgOperatorBlend(program, word, n);
        colors[top - 1u] = mix(ca, cb, csgRightWeight(op, a, b, k));
        stack[top - 1u] = csgCombine(op, a, b, k);
    }
    return colors[0];
}

// The pruning grid an object's distance reads: a group's (csgGridOf), none for a primitive.
CsgGrid objectSdfGrid(uint type, vec4 a) {
    if (scenePrimitiveType(kPrimCsg) && type == kPrimCsg) return csgGridOf(a);
    return csgNoGrid();
}

// An object's own distance in its frame: a primitive's SDF, or a group's program at q, its grid
// given (objectSdfGrid).
float objectSdfIn(uint type, vec3 q, vec4 a, vec4 b, CsgGrid grid) {
    if (scenePrimitiveType(kPrimCsg) && type == kPrimCsg) return csgDistance(csgProgramIn(grid, a, b, q, uvec2(0u)), q);
    return primitiveDistance(type, q, a, b);
}

float objectSdf(uint type, vec3 q, vec4 a, vec4 b) { return objectSdfIn(type, q, a, b, objectSdfGrid(type, a)); }

// The primitive evaluations one objectSdf at q makes and their summed cost: whole (objectEvaluations
// and objectCost) but for a group inside its pruning grid, its cell program's.
uvec2 objectEvaluationsAt(uint type, vec3 q, vec4 a, uvec2 whole) {
    if (!scenePrimitiveType(kPrimCsg) || type != kPrimCsg) return whole;
    CsgProgram program = csgProgramAt(a, vec4(0.0), q, whole); // only its counts
    return uvec2(program.evaluations, program.work);
}

#endif
