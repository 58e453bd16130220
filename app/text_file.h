// Reading a whole file, with the one error message every loader uses.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hart {

// A file that cannot be read. what() is "PATH: cannot read file: REASON", one line.
class FileReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The file's bytes. Throws FileReadError (a directory too: it opens, then fails to read).
std::string readTextFile(const std::filesystem::path& path);

} // namespace hart
