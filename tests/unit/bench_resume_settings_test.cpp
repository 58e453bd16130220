// `hart bench --resume`: the settings an interrupted run recorded are the ones its remaining cases
// run with, min_frames included, and a results.json from before that setting resumes with its
// default. No GPU: the folder is written by hand.
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "cli/bench_resume.h"
#include "temporary_directory.h"

namespace hart {
namespace {

using Json = nlohmann::json;

Json quickSettings() {
    BenchCommandOptions fresh;
    fresh.suite = "quick";
    fresh.minFrames = 25;
    return benchSettingsJson(fresh);
}

// Writes DIR/results.json of a run with these settings and no finished case, and reads it back.
BenchCommandOptions resumed(const TemporaryDirectory& dir, const Json& settings) {
    std::ofstream(dir.path() / "results.json") << Json{{"run", {{"settings", settings}}}, {"cases", Json::array()}}.dump();
    BenchCommandOptions options;
    options.resume = dir.path().string();
    BenchCommandOptions read;
    FinishedCases finished;
    readInterruptedRun(options, read, finished);
    return read;
}

std::string resumeError(const TemporaryDirectory& dir, const Json& settings) {
    try {
        resumed(dir, settings);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(BenchResumeSettings, MinFramesIsRecordedAndKept) {
    const TemporaryDirectory dir("bench_resume_min_frames");
    EXPECT_EQ(quickSettings().at("min_frames"), 25);
    const BenchCommandOptions read = resumed(dir, quickSettings());
    EXPECT_EQ(read.minFrames, 25u);
    EXPECT_EQ(read.suite, "quick");
    EXPECT_EQ(read.frames, 0u);
}

TEST(BenchResumeSettings, ARunFromBeforeMinFramesResumesWithTheDefault) {
    const TemporaryDirectory dir("bench_resume_no_min_frames");
    Json settings = quickSettings();
    settings.erase("min_frames");
    EXPECT_EQ(resumed(dir, settings).minFrames, kBenchDefaultMinFrames);
}

TEST(BenchResumeSettings, AMinFramesTheCommandLineRefusesIsRefused) {
    const TemporaryDirectory dir("bench_resume_bad_min_frames");
    Json settings = quickSettings();
    settings["min_frames"] = 0;
    const std::string file = (dir.path() / "results.json").string();
    EXPECT_EQ(resumeError(dir, settings), "--resume: " + file + ": run.settings.min_frames: expected a whole number from 1 to 1000000, got 0");
    settings["min_frames"] = "ten";
    EXPECT_EQ(resumeError(dir, settings), "--resume: " + file + ": run.settings.min_frames: expected a number, got string");
}

} // namespace
} // namespace hart
