// `hart bench --resume DIR`: an interrupted run read back from DIR/results.json, its settings
// checked as the command line checks them, so that the rest of its cases run exactly as asked.
// Every refusal is one line, "--resume: FILE: what", naming the field.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/bench_command.h"
#include "measure/bench_results.h"

namespace hart {

// Limits of the options, shared by the command line (addBenchCommand) and a resumed run's settings.
inline constexpr double kBenchMinSeconds = 0.01, kBenchMaxSeconds = 3600.0;
inline constexpr unsigned kBenchMaxFrames = 1000000, kBenchMaxWarmup = 1000;

// run.settings: what makes the plan and its cases. Scene paths are absolute: a resume may start
// from another working directory.
nlohmann::json benchSettingsJson(const BenchCommandOptions& options);

// Reads an interrupted run's results.json (options.resume names its folder): its settings into
// `settings` (output folder = the resumed one; --validation also from `options`), its finished
// cases into `finished`. Returns its "run" record.
nlohmann::json readInterruptedRun(const BenchCommandOptions& options, BenchCommandOptions& settings, FinishedCases& finished);

// Refuses finished cases that lack a field of a results.csv column (written by another hart): the
// CSV is made again from them. Called once results.json and the plan made from its settings have
// passed, so that their errors come first.
void checkFinishedCases(const std::filesystem::path& dir, const FinishedCases& finished);

// Throws "--resume: FILE: what".
[[noreturn]] void badResume(const std::filesystem::path& file, const std::string& what);

} // namespace hart
