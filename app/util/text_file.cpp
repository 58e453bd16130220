#include "util/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace hart {
namespace {
struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
} // namespace

std::string readTextFile(const std::filesystem::path& path, std::uint64_t maxBytes, const char* limitName) {
    const std::string source = path.string();
    const auto cannotRead = [&](int error) { return FileReadError(source + ": cannot read file: " + std::strerror(error)); };
    const auto tooLong = [&](std::uint64_t bytes) {
        return FileReadError(source + ": file is " + std::to_string(bytes >> 20) + " MiB, more than the " + std::to_string(maxBytes >> 20) +
                             " MiB " + limitName);
    };
    errno = 0;
    const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(source.c_str(), "rb"));
    if (!file) throw cannotRead(errno);
    // A regular file's size is known up front: refuse before allocating anything for it.
    std::error_code sizeError;
    const std::uintmax_t size = std::filesystem::file_size(path, sizeError);
    if (!sizeError && size > maxBytes) throw tooLong(size);
    std::string text;
    if (!sizeError) text.reserve(size); // one allocation, not a doubling copy per power of two (200 MB scenes)
    char buffer[1 << 16];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        if (text.size() + count > maxBytes) throw tooLong(text.size() + count);
        text.append(buffer, count);
    }
    if (std::ferror(file.get())) throw cannotRead(errno); // a directory opens, then fails here with EISDIR
    return text;
}

} // namespace hart
