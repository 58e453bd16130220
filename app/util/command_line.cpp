#include "util/command_line.h"

#include <algorithm>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "util/build_info.h"
#include "util/message_text.h"
#include "util/suggest.h"

namespace hart {
namespace {

std::vector<std::string> flagNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
        for (const std::string& name : option->get_snames()) names.push_back("-" + name);
    }
    return names;
}

std::vector<std::string> commandNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
    return names;
}

} // namespace

void setUpCommandLine(CLI::App& app, std::string_view program) {
    app.name(std::string(program));
    app.set_version_flag("--version", versionText());
}

std::string usageErrorText(const CLI::App& app, int argc, const char* const* argv, const CLI::ParseError& error) {
    const std::vector<std::string> commands = commandNames(app);
    const CLI::App* scope = &app;
    bool commandSeen = commands.empty();
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--") break; // the rest are values
        if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
            const std::string name = arg.substr(0, arg.find('='));
            std::vector<std::string> known = flagNames(*scope);
            if (scope != &app) {
                for (std::string& n : flagNames(app)) known.push_back(std::move(n)); // --help, --version
            }
            if (std::find(known.begin(), known.end(), name) == known.end()) {
                return "unknown flag " + name + (scope == &app ? "" : " for " + scope->get_name()) + didYouMean(name, known);
            }
            continue;
        }
        if (commandSeen || arg.rfind('-', 0) == 0) continue;
        // The first word that is no flag is the command; a flag's value never comes first, as
        // none of the programs with commands takes options before it.
        commandSeen = true;
        const std::vector<const CLI::App*> named = app.get_subcommands([&](const CLI::App* sub) { return sub->check_name(arg); });
        if (!named.empty()) {
            scope = named.front();
            continue;
        }
        return "unknown command " + arg + didYouMean(arg, commands) + ": expected " + wordList(commands);
    }
    if (!commands.empty() && scope == &app && !commandSeen) return "no command given: expected " + wordList(commands) + " (try --help)";
    return error.what();
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, const char* const* argv) {
    try {
        app.parse(argc, argv);
        return std::nullopt;
    } catch (const CLI::Success& e) { // --help, --help-all, --version
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return printFailure(app.get_name(), usageErrorText(app, argc, argv, e), kExitUsage);
    }
}

} // namespace hart
