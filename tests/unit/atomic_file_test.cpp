// atomic_file.h and message_text.h: what every executable's outputs and failures rely on.
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "util/atomic_file.h"
#include "util/message_text.h"
#include "temporary_directory.h"

namespace hart {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return (std::ostringstream{} << in.rdbuf()).str();
}

// Names in dir other than the ones expected: a temporary left behind shows up here.
std::size_t entriesIn(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++n;
    return n;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(AtomicFile, ReplacesARegularFileAndLeavesNoTemporary) {
    TemporaryDirectory dir("atomic_replace");
    const fs::path file = dir.path() / "a.json";
    writeFileAtomically(file, "old");
    writeFileAtomically(file, "new");
    EXPECT_EQ(readText(file), "new");
    EXPECT_EQ(entriesIn(dir.path()), 1u);
}

TEST(AtomicFile, ASymlinkStaysAndItsTargetIsReplaced) {
    TemporaryDirectory dir("atomic_symlink");
    writeFileAtomically(dir.path() / "target.json", "old");
    fs::create_symlink("target.json", dir.path() / "link.json");
    writeFileAtomically(dir.path() / "link.json", "new");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.path() / "link.json")));
    EXPECT_EQ(readText(dir.path() / "target.json"), "new");
    EXPECT_EQ(entriesIn(dir.path()), 2u);
}

TEST(AtomicFile, ADeviceIsWrittenThroughNotReplaced) {
    ASSERT_TRUE(fs::is_character_file("/dev/null"));
    writeFileAtomically("/dev/null", "bytes");
    EXPECT_TRUE(fs::is_character_file("/dev/null")); // before, the rename made it a regular file
}

TEST(AtomicFile, ADirectoryIsRefusedByName) {
    TemporaryDirectory dir("atomic_directory");
    EXPECT_EQ(errorOf([&] { writeFileAtomically(dir.path(), "x"); }), dir.path().string() + ": is a directory, expected a file name");
}

TEST(AtomicFile, ANameNearTheFileSystemLimitStillGetsATemporary) {
    TemporaryDirectory dir("atomic_long_name");
    // Appended in place: GCC 12 sees a false array bound in operator+ on a temporary string.
    std::string name(250, 'a');
    name += ".png";
    const fs::path file = dir.path() / name;
    writeFileAtomically(file, "x");
    EXPECT_EQ(readText(file), "x");
}

TEST(AtomicFile, AWriterThatFailsLeavesTheOldFileAndNamesThePathNotTheTemporary) {
    TemporaryDirectory dir("atomic_failed_writer");
    const fs::path file = dir.path() / "a.png";
    writeFileAtomically(file, "old");
    const std::string error = errorOf([&] {
        replaceFileAtomically(file, [](const fs::path& tmp) { throw std::runtime_error(tmp.string() + ": cannot write PNG"); });
    });
    EXPECT_EQ(error, file.string() + ": cannot write PNG");
    EXPECT_EQ(readText(file), "old");
    EXPECT_EQ(entriesIn(dir.path()), 1u);
}

TEST(AtomicFile, PendingFilesReplaceNothingUntilCommitted) {
    TemporaryDirectory dir("atomic_pending");
    const fs::path image = dir.path() / "a.png";
    writeFileAtomically(image, "old");
    {
        PendingFile pending(image, std::string_view("new"));
        EXPECT_EQ(readText(image), "old");
    } // destroyed uncommitted, as when the second of two outputs cannot be written
    EXPECT_EQ(readText(image), "old");
    EXPECT_EQ(entriesIn(dir.path()), 1u);
}

TEST(AtomicFile, SameFileSeesThroughSymlinksAndDots) {
    TemporaryDirectory dir("atomic_same_file");
    writeFileAtomically(dir.path() / "scene.json", "{}");
    fs::create_symlink("scene.json", dir.path() / "link.json");
    EXPECT_TRUE(sameFile(dir.path() / "link.json", dir.path() / "scene.json"));
    EXPECT_TRUE(sameFile(dir.path() / "sub" / ".." / "new.json", dir.path() / "new.json"));
    EXPECT_FALSE(sameFile(dir.path() / "other.json", dir.path() / "scene.json"));
}

TEST(MessageText, ControlCharactersAndBrokenUtf8AreEscapedSoAMessageStaysOneLine) {
    EXPECT_EQ(printableMessage("--camera a\nb\x1b[31m"), "--camera a\\x0Ab\\x1B[31m");
    EXPECT_EQ(printableMessage("caf\xC3\xA9 \xFF"), "caf\xC3\xA9 \\xFF");
}

TEST(MessageText, ALongMessageKeepsItsStartAndEnd) {
    const std::string message = "start " + std::string(100'000, 'x') + " end";
    const std::string printed = printableMessage(message);
    EXPECT_LE(printed.size(), kMaxMessageChars + 64);
    EXPECT_EQ(printed.substr(0, 6), "start ");
    EXPECT_EQ(printed.substr(printed.size() - 4), " end");
    EXPECT_NE(printed.find("bytes left out"), std::string::npos);
}

} // namespace
} // namespace hart
