// What `hart bench` runs: the scenes, and the cases (scene x camera x configuration x size).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "util/command_line.h"

namespace hart {

struct BenchCase {
    std::size_t scene = 0;      // index into BenchPlan::scenes
    std::string camera;
    std::string bounds;         // none, sphere, box, or "scene" (each object's own)
    std::string bvh = "none";   // none, sphere, box
    std::string traversal = "none"; // with a BVH: paper (the paper's builder and query), pruned or nearest (binned SAH,
                                    // branch and bound); ray (ray-versus-bound culling) with or without one
    std::uint32_t width = 600;
    std::uint32_t height = 600;
    std::string path = "fragment"; // fragment, compute or tiled (the trace pipeline; path=auto is resolved to one)
    float relaxation = 0.0f;       // over-relaxation of the march (0: the plain march)
    std::string csgPruning = "grid"; // grid or none (CsgPruning); none only in scenes with a CSG group

    // A file-name-safe identifier, unique within a run:
    // <scene>-<camera>-<bounds>[-ray | -bvh<kind>-<traversal>][-relax<w>][-compute][-unpruned]-<W>x<H>.
    std::string id(const std::vector<Scene>& scenes) const;
};

// Why a combination of the axes runs no case of its own, as hart bench reports it.
inline constexpr const char* kSkipBruteForceOnce = "without a BVH, paper, pruned and nearest are one brute-force case";
inline constexpr const char* kSkipRayOncePerBvh = "ray culling runs once per BVH, with the first bounds listed";
inline constexpr const char* kSkipRelaxedRay = "ray culling ignores relaxation and runs once, unrelaxed";
inline constexpr const char* kSkipTiledQueries = "the tiled path serves ray culling only";
inline constexpr const char* kSkipAutoListed = "path auto chose a path listed too";

struct BenchPlan {
    std::string suite;          // the named suite, or "custom"
    std::vector<Scene> scenes;
    std::vector<BenchCase> cases;
    std::map<std::string, std::size_t> skipped; // combinations of the axes that run no case, by reason
};

// A trivial pass hart bench times beside its cases, the device's floor (measure/bench_report.h
// BenchFloor): both passes for every image size and kind of pass (fragment, or compute for the
// compute and tiled paths) of the plan's cases, from the first such case's scene and camera.
struct BenchFloorCase {
    std::size_t scene = 0;
    std::string camera;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string path; // fragment or compute
    std::string pass; // constant or rays
};

std::vector<BenchFloorCase> benchFloorCases(const BenchPlan& plan);

// Axes from --configs, e.g. "bounds=none,sphere,box bvh=none,box traversal=paper,pruned path=fragment,compute
// relaxation=0,0.5".
// An empty axis: the suite's own.
struct BenchConfigAxes {
    std::vector<std::string> bounds;
    std::vector<std::string> bvh;
    std::vector<std::string> traversal;
    std::vector<std::string> path;
    std::vector<float> relaxation;
    std::vector<std::string> csgPruning;
};

// Parses --configs; throws UsageError naming the offending word. A key given twice, a value
// listed twice and an empty value are refused: each would run a case twice under one id, or
// silently drop what was asked.
BenchConfigAxes parseConfigAxes(const std::string& text);

struct BenchPlanRequest {
    std::string suite;                    // paper, scaling, quick, csg; empty with scene files
    std::vector<std::string> sceneFiles;
    BenchConfigAxes axes;
    std::uint32_t width = 0;              // 0: the suite's or scene's own
    std::uint32_t height = 0;
    std::size_t maxObjects = 0;           // only scenes of at most this many objects (the scaling suite's walls
                                          // above it are not even generated); 0: every scene
};

// The paper suite: its six shapes x {none, sphere, box} bounds and Low/Medium/High, each with
// cameras close and normal, at 600x600. quick: a few 64x64 cases for tests. scaling: random
// scenes of growing object count. csg: LipschitzPruning's trees and molecule (tests/scenes/lp/). Throws UsageError on bad requests (two scenes of one name
// included: case ids, and so image names, must be unique), SceneError on unreadable scene files.
BenchPlan makeBenchPlan(const BenchPlanRequest& request);

} // namespace hart
