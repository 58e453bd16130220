// How every executable (hart, hart-demo, hart-scenegen, hart-imgdiff) reads its command line, so
// that all four follow one convention: --help and --version print and exit 0; a usage error is
// one line, "PROGRAM: what was wrong", with a suggestion for a mistyped flag or command, and exit
// status 2; any other failure is one line and status 1.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "util/cli_forward.h"

#include "util/usage_error.h"

namespace hart {

// Names the program and adds --version. (Each option with a fixed default shows it in the help
// through capture_default_str; one whose default depends on the scene or on --accel says so.)
void setUpCommandLine(CLI::App& app, std::string_view program);

// Parses argv. Returns the exit status when the program is done (0 after --help or --version,
// 2 after a usage error, printed), or nothing when it should go on.
std::optional<int> parseCommandLine(CLI::App& app, int argc, const char* const* argv);

// The usage error parseCommandLine reports for argv when CLI11 refused it: an unknown flag or
// command named with the closest known one, else CLI11's own message. Exposed for its tests.
std::string usageErrorText(const CLI::App& app, int argc, const char* const* argv, const CLI::ParseError& error);

} // namespace hart
