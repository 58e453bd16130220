// hart: the headless command line. One error policy: every failure is one line on stderr,
// "hart: ...", and a non-zero exit; nothing half-written is left behind.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>
#include <vulkan/vulkan_raii.hpp>

#include "cli/bench_command.h"
#include "cli/bench_plan.h"
#include "util/build_info.h"
#include "util/message_text.h"
#include "cli/render_command.h"
#include "scene/scene_json.h"

namespace {

int fail(const char* what, int code) {
    std::fprintf(stderr, "%s\n", hart::printableMessage(std::string("hart: ") + what).c_str());
    return code;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"hart: a Vulkan sphere tracer for scenes of many signed distance fields"};
    app.require_subcommand(1);
    app.set_version_flag("--version", hart::versionText());
    hart::RenderCommandOptions render;
    hart::addRenderCommand(app, render);
    hart::BenchCommandOptions bench;
    hart::addBenchCommand(app, bench);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(e.what(), 2);
    }

    try {
        if (app.got_subcommand("render")) return hart::runRenderCommand(render);
        if (app.got_subcommand("bench")) {
            std::string commandLine;
            for (int i = 0; i < argc; ++i) commandLine += (i ? " " : "") + std::string(argv[i]);
            return hart::runBenchCommand(bench, commandLine);
        }
    } catch (const hart::BenchRequestError& e) {
        return fail(e.what(), 2); // a request that cannot run as asked: a usage error, as a bad flag
    } catch (const hart::SceneError& e) {
        return fail(e.what(), 1);
    } catch (const vk::SystemError& e) {
        return fail((std::string("Vulkan error: ") + e.what()).c_str(), 1);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
    return fail("no command given (try --help)", 2);
}
