// hart-demo: the sphere tracer in a window. One error policy, as hart's: every failure is one line
// on stderr, "hart-demo: ...", and a non-zero exit; nothing half-written is left behind.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>
#include <vulkan/vulkan_raii.hpp>

#include "util/build_info.h"
#include "util/message_text.h"
#include "demo/demo_app.h"
#include "demo/demo_options.h"

namespace {

int fail(const std::string& what, int code) {
    std::fprintf(stderr, "%s\n", hart::printableMessage("hart-demo: " + what).c_str());
    return code;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"hart-demo: the hart sphere tracer in a window, with camera controls, an overlay and hot reload"};
    app.set_version_flag("--version", hart::versionText());
    hart::DemoOptions options;
    hart::addDemoOptions(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(e.what(), 2);
    }

    try {
        return hart::runDemo(options);
    } catch (const vk::SystemError& e) {
        return fail(std::string("Vulkan error: ") + e.what(), 1);
    } catch (const std::exception& e) {
        return fail(e.what(), 1);
    }
}
