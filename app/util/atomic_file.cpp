#include "util/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace hart {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& why) { throw std::runtime_error(path.string() + ": " + why); }

// A short name of its own in dir: the process and a counter, not the target's name, so that a
// target whose name is near the file-system limit still gets a temporary.
fs::path createTemporaryIn(const fs::path& dir, const fs::path& pathForMessages) {
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path tmp = dir / (".hart-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp");
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return tmp;
        }
        if (errno != EEXIST) fail(pathForMessages, std::string("cannot write: ") + std::strerror(errno));
    }
    fail(pathForMessages, "cannot write: no free temporary name in " + dir.string());
}

// Every mention of the temporary in a writer's message names the user's path instead.
std::string renamedInMessage(std::string message, const fs::path& tmp, const fs::path& path) {
    const std::string from = tmp.string(), to = path.string();
    for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
        message.replace(at, from.size(), to);
    }
    return message;
}

void copyInto(const fs::path& from, const fs::path& to, const fs::path& pathForMessages) {
    std::ifstream in(from, std::ios::binary);
    std::ofstream out(to, std::ios::binary);
    if (!out) fail(pathForMessages, std::string("cannot open for writing: ") + std::strerror(errno));
    out << in.rdbuf();
    out.flush();
    if (!in || !out) fail(pathForMessages, "write failed");
}

} // namespace

PendingFile::PendingFile(const fs::path& path, const std::function<void(const fs::path&)>& writeTo) : path_(path), target_(path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec); // through symlinks
    if (fs::is_directory(status)) fail(path, "is a directory, expected a file name");
    if (fs::is_regular_file(status)) {
        if (fs::is_symlink(fs::symlink_status(path, ec))) target_ = fs::canonical(path, ec);
        if (ec) fail(path, "cannot resolve symlink: " + ec.message());
    } else if (fs::exists(status) || fs::is_symlink(fs::symlink_status(path, ec))) {
        writeThrough_ = true; // a device, FIFO or socket, or a symlink to nothing that opening creates
    } else if (path.has_parent_path()) {
        fs::create_directories(path.parent_path(), ec);
        if (ec) fail(path, "cannot create directory " + path.parent_path().string() + ": " + ec.message());
    }
    const fs::path dir = writeThrough_ ? fs::temp_directory_path() : target_.parent_path();
    temporary_ = createTemporaryIn(dir.empty() ? fs::path(".") : dir, path);
    try {
        writeTo(temporary_);
    } catch (const std::exception& e) {
        fs::remove(temporary_, ec);
        throw std::runtime_error(renamedInMessage(e.what(), temporary_, path));
    }
}

PendingFile::~PendingFile() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove(temporary_, ignored);
}

void PendingFile::commit() {
    std::error_code ec;
    if (writeThrough_) {
        copyInto(temporary_, target_, path_);
        fs::remove(temporary_, ec);
    } else {
        fs::rename(temporary_, target_, ec);
        if (ec) fail(path_, "cannot write: " + ec.message()); // the destructor removes the temporary
    }
    committed_ = true;
}

void replaceFileAtomically(const fs::path& path, const std::function<void(const fs::path&)>& writeTo) {
    PendingFile(path, writeTo).commit();
}

PendingFile::PendingFile(const fs::path& path, std::string_view bytes)
    : PendingFile(path, [&](const fs::path& tmp) {
          std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
          if (!out) fail(tmp, "cannot open for writing");
          out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
          out.flush();
          if (!out) fail(tmp, "write failed");
      }) {}

void writeFileAtomically(const fs::path& path, std::string_view bytes) { PendingFile(path, bytes).commit(); }

bool sameFile(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec), cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return !ec && ca == cb;
}

} // namespace hart
