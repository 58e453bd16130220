// hart-scenegen: writes the paper's scenes, or a random scene, as scene files, or converts
// LipschitzPruning's scene files into them.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "util/command_line.h"
#include "util/flag_checks.h"
#include "scenegen/lp_import.h"
#include "scenegen/paper_scenes.h"
#include "scenegen/random_scene.h"
#include "scene/scene_json.h"
#include "util/text_file.h"

namespace {

constexpr const char* kProgram = "hart-scenegen";
constexpr std::string_view kSeedRange = "0 .. 18446744073709551615";
static_assert(std::numeric_limits<std::uint64_t>::max() == 18446744073709551615u);

void writePaperScenes(const std::filesystem::path& outDir) {
    for (const std::filesystem::path& path : hart::writePaperScenes(outDir)) std::printf("%s\n", path.string().c_str());
}

// A seed is any integer 0 .. 2^64-1. CLI11's own conversion wraps -1 to 2^64-1 and saturates
// 2^64 and beyond to it, so distinct flags would silently give the same scene.
std::string seedError(const std::string& text) {
    std::uint64_t seed = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (error == std::errc() && end == text.data() + text.size()) return {};
    return "expected an integer in " + std::string(kSeedRange) + ", got " + text;
}

int run(int argc, char** argv) {
    CLI::App app{"Writes the paper's scenes, or a random scene, as hart scene files, or imports LipschitzPruning's."};
    hart::setUpCommandLine(app, kProgram);
    app.require_subcommand(1);

    std::filesystem::path paperOut;
    CLI::App* paper = app.add_subcommand("paper", "write the paper's nine scenes as DIR/<name>.json");
    paper->add_option("--out", paperOut, "output folder (created if missing)")->required();

    hart::RandomSceneOptions options;
    std::string layout = "uniform";
    std::filesystem::path randomOut;
    const std::string countRange = "1 .. " + std::to_string(hart::kMaxSceneObjects) + " (kMaxSceneObjects)";
    const CLI::Validator countCheck(
        [&countRange](const std::string& text) {
            std::size_t count = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), count);
            const bool isCount = error == std::errc() && end == text.data() + text.size() && count >= 1 &&
                                 count <= hart::kMaxSceneObjects;
            return isCount ? std::string() : "expected an object count in " + countRange + ", got " + text;
        },
        countRange);
    CLI::App* random = app.add_subcommand("random", "write a random scene of mixed primitives");
    random->add_option("--count", options.count, "number of objects")->required()->check(countCheck);
    random->add_option("--seed", options.seed, "random seed; the same seed gives the same file")
        ->check(CLI::Validator(seedError, std::string(kSeedRange)))
        ->capture_default_str();
    random->add_option("--layout", layout, "where objects go")
        ->check(hart::oneOfFlag({"grid", "uniform", "clustered", "wall"}))
        ->capture_default_str();
    random->add_flag("--non-overlapping", options.nonOverlapping, "no two objects' bounding boxes intersect");
    random->add_option("--out", randomOut, "scene file to write")->required();

    std::filesystem::path importIn, importOut;
    CLI::App* importLp = app.add_subcommand("import-lp", "convert a LipschitzPruning scene file (its CSG tree, its default view) to a hart scene");
    importLp->add_option("file", importIn, "LipschitzPruning scene file (.json)")->required();
    importLp->add_option("--out", importOut, "scene file to write")->required();

    if (const std::optional<int> done = hart::parseCommandLine(app, argc, argv)) return *done;

    if (paper->parsed()) {
        writePaperScenes(paperOut);
    } else if (importLp->parsed()) {
        std::string text;
        try {
            text = hart::readTextFile(importIn, hart::kMaxSceneFileBytes, "limit for a scene file (kMaxSceneFileBytes)");
        } catch (const hart::FileReadError& e) {
            throw hart::SceneError(hart::oneLine(e.what()));
        }
        hart::saveScene(hart::importLipschitzPruning(text, importIn.string()), importOut);
        std::printf("%s\n", importOut.string().c_str());
    } else {
        options.layout = *hart::findLayout(layout);   // oneOfFlag above admits only known names
        hart::saveScene(hart::randomScene(options), randomOut);
        std::printf("%s\n", randomOut.string().c_str());
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& error) {
        return hart::printFailure(kProgram, error.what(), hart::kExitFailure);
    }
}
