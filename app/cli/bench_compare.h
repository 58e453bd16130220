// `hart bench --compare`: two runs matched case by case. Timing ratios are reported only, since
// machines are noisy; counters do not depend on the machine, so a changed counter fails.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hart {

struct BenchCompareTolerance {
    double relative = 0.001;    // per-pixel counters: |new - old| <= relative * |old|
    std::uint64_t pixels = 8;   // pixel counts (hit_pixels, miss_pixels, ...): |new - old| <= pixels
};

// What a comparison reads from one results.json; a file of counters alone (tests/pinned/) is one too.
struct BenchCaseResults {
    std::string id;
    std::optional<double> medianMs;          // gpu.median_ms, absent in a counters-only file
    std::map<std::string, double> counters;
};

struct BenchResultsFile {
    std::string source;                      // the file name, for messages
    std::vector<BenchCaseResults> cases;
};

// Both throw std::runtime_error as one line naming the file and the field: "old.json: cases[2].id: missing".
BenchResultsFile parseBenchResults(const nlohmann::json& document, const std::string& source);
BenchResultsFile loadBenchResults(const std::filesystem::path& path);

// A JSON file's document; throws std::runtime_error "FILE: not valid JSON: ..." (or the reason it
// cannot be read) as one line, without nlohmann's exception tag.
nlohmann::json loadJsonFile(const std::filesystem::path& path);

struct CounterChange {
    std::string name;
    std::optional<double> oldValue;          // absent: a counter the old file lacks (reported, never fails)
    std::optional<double> newValue;          // absent: the new file lost a counter (fails)
    bool beyondTolerance = false;
};

struct CaseComparison {
    std::string id;
    std::optional<double> timeRatio;         // new / old gpu.median_ms, when both files have it
    std::vector<CounterChange> counters;     // every counter of either file, by name
};

struct BenchComparison {
    std::vector<CaseComparison> cases;       // in the new file's order
    std::vector<std::string> onlyOld;
    std::vector<std::string> onlyNew;

    std::size_t regressions() const;         // counters beyond tolerance, over all cases
};

BenchComparison compareBenchResults(const BenchResultsFile& oldRun, const BenchResultsFile& newRun,
                                    const BenchCompareTolerance& tolerance);

// The report `hart bench --compare` prints: per case its time ratio line and the counters that
// moved (verbose: every counter, moved or not, and per case those the old file lacks), then cases
// in one file only, the geometric mean of the ratios and the summary line.
std::string formatComparison(const BenchComparison& comparison, const BenchCompareTolerance& tolerance, bool verbose = false);

// Prints the report on stdout; with regressions, one line "hart: N counter regression(s) ..." on
// stderr and returns 3 (the exit status). With no case in both files nothing was checked, which
// must not pass for a match: one line "hart: no case ... in common" and 1. Else 0.
int reportComparison(const BenchResultsFile& oldRun, const BenchResultsFile& newRun, const BenchCompareTolerance& tolerance,
                     bool verbose = false);

} // namespace hart
