// The usage error every executable prints for a mistyped flag or command (util/command_line.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "util/command_line.h"

namespace hart {
namespace {

struct TwoCommands {
    CLI::App app{"test"};
    std::string shading = "paper";
    std::string suite;
    TwoCommands() {
        setUpCommandLine(app, "prog");
        app.require_subcommand(1);
        app.add_subcommand("render", "")->add_option("--shading", shading);
        app.add_subcommand("bench", "")->add_option("--suite", suite);
    }
    // What parsing args prints, or "" when they parse.
    std::string error(std::vector<const char*> args) {
        args.insert(args.begin(), "prog");
        try {
            app.parse(static_cast<int>(args.size()), args.data());
        } catch (const CLI::ParseError& e) {
            return usageErrorText(app, static_cast<int>(args.size()), args.data(), e);
        }
        return "";
    }
};

TEST(CommandLine, MistypedFlagNamesTheClosestOfItsCommand) {
    EXPECT_EQ(TwoCommands().error({"render", "--shadng", "lit"}), "unknown flag --shadng for render (did you mean --shading?)");
    EXPECT_EQ(TwoCommands().error({"render", "--shadng=lit"}), "unknown flag --shadng for render (did you mean --shading?)");
    // --suite is bench's, not render's: no suggestion from another command.
    EXPECT_EQ(TwoCommands().error({"render", "--suit", "x"}), "unknown flag --suit for render");
    EXPECT_EQ(TwoCommands().error({"--verison"}), "unknown flag --verison (did you mean --version?)");
}

TEST(CommandLine, MistypedCommandNamesTheClosest) {
    EXPECT_EQ(TwoCommands().error({"rendr"}), "unknown command rendr (did you mean render?): expected render or bench");
    EXPECT_EQ(TwoCommands().error({"draw"}), "unknown command draw: expected render or bench");
    EXPECT_EQ(TwoCommands().error({}), "no command given: expected render or bench (try --help)");
}

TEST(CommandLine, ValuesAfterDoubleDashAreNotFlags) {
    EXPECT_EQ(TwoCommands().error({"render", "--shading", "lit"}), "");
    // After "--" a word that looks like a flag is a value: CLI11's own message stands.
    EXPECT_NE(TwoCommands().error({"render", "--", "--shadng"}).find("--shadng"), std::string::npos);
    EXPECT_EQ(TwoCommands().error({"render", "--", "--shadng"}).find("did you mean"), std::string::npos);
}

TEST(CommandLine, ParseReturnsTwoForAUsageErrorAndNothingToGoOn) {
    TwoCommands bad;
    const std::vector<const char*> badArgs{"prog", "rendr"};
    testing::internal::CaptureStderr();
    EXPECT_EQ(parseCommandLine(bad.app, 2, badArgs.data()), std::optional<int>(kExitUsage));
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "prog: unknown command rendr (did you mean render?): expected render or bench\n");
    TwoCommands good;
    const std::vector<const char*> goodArgs{"prog", "render", "--shading", "lit"};
    EXPECT_EQ(parseCommandLine(good.app, 4, goodArgs.data()), std::nullopt);
    EXPECT_EQ(good.shading, "lit");
}

} // namespace
} // namespace hart
