// `hart bench`: a matrix of cases, each timed with GPU timestamps over many frames after warm-up,
// then counted in a separate pass; results, images and heatmaps written as it goes, a line per
// finished case on stderr (bench_progress.h). At the end: the fastest configuration of each view
// on stdout, report.md and the plots (bench_plots.h), and with --compare the comparison with an
// earlier run (bench_compare.h).
#pragma once

#include <string>
#include <vector>

#include "util/cli_forward.h"

namespace hart {

// Timed frames every case gets at least, past --seconds if need be: p5 and p95 of fewer frames
// are the extremes, not percentiles.
inline constexpr unsigned kBenchDefaultMinFrames = 10;

struct BenchCommandOptions {
    std::string suite;
    std::vector<std::string> scenes;
    std::string configs;
    double seconds = 2.0;   // timed seconds per case (wall clock), unless frames is set
    unsigned minFrames = kBenchDefaultMinFrames; // with seconds: timing goes on until this many frames
    unsigned frames = 0;    // exact timed frame count; 0: use seconds (and minFrames)
    unsigned warmup = 3;    // untimed frames first: the first pays for the shader JIT
    unsigned width = 0;
    unsigned height = 0;
    unsigned maxObjects = 0; // only scenes of at most this many objects; 0: every scene
    double motion = 0.0;     // --motion: every scene's CSG leaves move this far (SceneMotion); 0: still
    unsigned csgCells = 0;   // --csg-cells: every scene's pruning grids; 0: kCsgGridCellsDefault
    std::string out = "bench-out";
    std::string device;
    bool validation = false;
    std::string compare;           // an earlier results.json: compare this run (or `against`) with it
    std::string against;           // a results.json to compare instead of running anything
    double counterTolerance = 0.1; // percent a per-pixel counter may change before it fails
    unsigned hitTolerance = 8;     // pixels a pixel count (hit_pixels, ...) may change before it fails
    bool verbose = false;          // --compare: every counter of every case, not only those that moved
    std::string resume;            // an interrupted run's folder: run its remaining cases with its settings
    bool noPlots = false;          // skip tools/bench_report.py's plots (report.md is written all the same)
    bool force = false;            // replace what an earlier run left in `out` (else a folder with files is refused)
};

// The clock of a moving scene's frames in hart bench: frame i (warm-up frames first) shows the
// motion at i times this, as at 60 frames a second, whatever the frames take.
inline constexpr double kBenchMotionFrameSeconds = 1.0 / 60.0;

// Exit status of a run stopped by SIGINT or SIGTERM (its finished cases are on disk).
inline constexpr int kBenchInterruptedStatus = 130;

void addBenchCommand(CLI::App& app, BenchCommandOptions& options);

int runBenchCommand(const BenchCommandOptions& options, const std::string& commandLine);

} // namespace hart
