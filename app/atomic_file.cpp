#include "atomic_file.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace hart {

namespace {
std::filesystem::path temporaryBeside(const std::filesystem::path& path) {
    // The extension is kept so writers that choose a format by extension still work.
    std::filesystem::path tmp = path;
    tmp.replace_filename("." + path.stem().string() + ".tmp" + std::to_string(::getpid()) + path.extension().string());
    return tmp;
}
} // namespace

void replaceFileAtomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path&)>& writeTo) {
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) throw std::runtime_error(path.parent_path().string() + ": cannot create directory: " + ec.message());
    }
    const std::filesystem::path tmp = temporaryBeside(path);
    try {
        writeTo(tmp);
        std::filesystem::rename(tmp, path);
    } catch (const std::filesystem::filesystem_error& e) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw std::runtime_error(path.string() + ": cannot write: " + e.code().message());
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw;
    }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
    replaceFileAtomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) throw std::runtime_error(path.string() + ": write failed");
    });
}

} // namespace hart
