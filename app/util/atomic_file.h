// Writes that never leave a half-written file: write a temporary beside the target, then rename.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace hart {

// Writes a file's content under a temporary name beside it (writeTo gets that name) and moves it
// onto the file in commit(); destroyed uncommitted, it removes the temporary, so a file written
// in two steps (hart render's image and statistics) can be prepared whole before either replaces
// what is there. What the path names decides how:
// - a regular file or nothing: replaced atomically (a symlink to a regular file: its target);
// - a device, FIFO or socket (/dev/null, /dev/stdout): written through, as a shell redirection
//   would, since renaming onto it would replace the device node with a plain file;
// - a directory: refused.
// Errors throw std::runtime_error naming the path the user gave, never the temporary.
class PendingFile {
public:
    PendingFile(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& writeTo);
    PendingFile(const std::filesystem::path& path, std::string_view bytes); // writes bytes
    PendingFile(const PendingFile&) = delete;
    PendingFile& operator=(const PendingFile&) = delete;
    ~PendingFile();

    void commit();

private:
    std::filesystem::path path_;      // as given, for messages
    std::filesystem::path target_;    // what commit() replaces or writes through
    std::filesystem::path temporary_; // the content until then
    bool writeThrough_ = false;
    bool committed_ = false;
};

// Writes bytes to path atomically. Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// Calls writeTo(temporaryPath) and moves the result onto path (PendingFile, committed at once).
// For writers that insist on opening the file themselves (OpenImageIO).
void replaceFileAtomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path&)>& writeTo);

// Whether a and b name the same file (or would, once created), through symlinks and "..".
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

} // namespace hart
