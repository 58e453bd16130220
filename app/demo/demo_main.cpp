// hart-demo: the sphere tracer in a window. One error policy, as hart's (util/command_line.h):
// every failure is one line on stderr, "hart-demo: ...", status 2 for a usage error and 1 for any
// other; nothing half-written is left behind.
#include <exception>
#include <string>

#include <CLI/CLI.hpp>
#include <vulkan/vulkan_raii.hpp>

#include "demo/demo_app.h"
#include "demo/demo_options.h"
#include "util/command_line.h"

int main(int argc, char** argv) {
    CLI::App app{"hart-demo: the hart sphere tracer in a window, with camera controls, an overlay and hot reload"};
    hart::setUpCommandLine(app, "hart-demo");
    hart::DemoOptions options;
    hart::addDemoOptions(app, options);
    if (const std::optional<int> done = hart::parseCommandLine(app, argc, argv)) return *done;

    try {
        return hart::runDemo(options);
    } catch (const hart::UsageError& e) {
        return hart::printFailure("hart-demo", e.what(), hart::kExitUsage);
    } catch (const vk::SystemError& e) {
        return hart::printFailure("hart-demo", std::string("Vulkan error: ") + e.what(), hart::kExitFailure);
    } catch (const std::exception& e) {
        return hart::printFailure("hart-demo", e.what(), hart::kExitFailure);
    }
}
