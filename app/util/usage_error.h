// The failure policy every executable shares, without the command-line parser: a usage error
// (a bad flag, or a mistake in what was asked found after the flags parsed) exits 2, any other
// failure 1, each reported as one line "PROGRAM: what was wrong". Kept apart from command_line.h
// so that the scene, acceleration and render layers can throw UsageError without parsing CLI11's
// headers (the largest the project includes) in every file.
#pragma once

#include <stdexcept>
#include <string_view>

namespace hart {

inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// A mistake in what the user asked for, found after the flags parsed (a camera the scene lacks,
// flags that cannot go together, a bench matrix with no case): exit 2, as a bad flag.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Prints "PROGRAM: message" as one line on stderr and returns status.
int printFailure(std::string_view program, std::string_view message, int status);

} // namespace hart
