// hart: the headless command line. One error policy (util/command_line.h): every failure is one
// line on stderr, "hart: ...", status 2 for a usage error and 1 for any other; nothing
// half-written is left behind.
#include <exception>
#include <string>

#include <CLI/CLI.hpp>
#include <vulkan/vulkan_raii.hpp>

#include "cli/bench_command.h"
#include "cli/render_command.h"
#include "scene/scene_json.h"
#include "util/command_line.h"

int main(int argc, char** argv) {
    CLI::App app{"hart: a Vulkan sphere tracer for scenes of many signed distance fields"};
    hart::setUpCommandLine(app, "hart");
    app.require_subcommand(1);
    hart::RenderCommandOptions render;
    hart::addRenderCommand(app, render);
    hart::BenchCommandOptions bench;
    hart::addBenchCommand(app, bench);
    if (const std::optional<int> done = hart::parseCommandLine(app, argc, argv)) return *done;

    try {
        if (app.got_subcommand("render")) return hart::runRenderCommand(render);
        std::string commandLine;
        for (int i = 0; i < argc; ++i) commandLine += (i ? " " : "") + std::string(argv[i]);
        return hart::runBenchCommand(bench, commandLine);
    } catch (const hart::UsageError& e) {
        return hart::printFailure("hart", e.what(), hart::kExitUsage); // asked for what cannot run: as a bad flag
    } catch (const hart::SceneError& e) {
        return hart::printFailure("hart", e.what(), hart::kExitFailure);
    } catch (const vk::SystemError& e) {
        return hart::printFailure("hart", std::string("Vulkan error: ") + e.what(), hart::kExitFailure);
    } catch (const std::exception& e) {
        return hart::printFailure("hart", e.what(), hart::kExitFailure);
    }
}
