#include "text_file.h"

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

std::string readTextFile(const std::filesystem::path& path) {
    const std::string source = path.string();
    const auto cannotRead = [&](int error) { return FileReadError(source + ": cannot read file: " + std::strerror(error)); };
    errno = 0;
    const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(source.c_str(), "rb"));
    if (!file) throw cannotRead(errno);
    std::string text;
    char buffer[1 << 16];
    std::size_t count = 0;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, count);
    if (std::ferror(file.get())) throw cannotRead(errno); // a directory opens, then fails here with EISDIR
    return text;
}

} // namespace hart
