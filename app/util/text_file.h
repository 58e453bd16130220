// Reading a whole file, with the one error message every loader uses.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

namespace hart {

// A file that cannot be read. what() is "PATH: cannot read file: REASON", one line.
class FileReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The file's bytes. Throws FileReadError (a directory too: it opens, then fails to read), and for a
// file longer than maxBytes, before reading it: "PATH: file is N MiB, more than the M MiB ...".
// The size is checked as the bytes come too, so a pipe or a growing file cannot get past it.
std::string readTextFile(const std::filesystem::path& path, std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max(),
                         const char* limitName = "limit");

} // namespace hart
