#include "util/image_codec.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <system_error>

namespace hart {

namespace {

constexpr const char* kModuleFile = "libhart_image_codec.so";

std::filesystem::path executableDirectory() {
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::filesystem::path{} : executable.parent_path();
}

const ImageCodec* loadImageCodec() {
    // Beside the executable first, so a copied build finds its own; the build tree's next, for the
    // binaries that stay in subfolders of it (tests/hart_tests).
    std::vector<std::filesystem::path> candidates;
    if (const std::filesystem::path directory = executableDirectory(); !directory.empty())
        candidates.push_back(directory / kModuleFile);
    candidates.emplace_back(HART_IMAGE_CODEC_BUILD_PATH);

    std::string tried;
    for (const std::filesystem::path& candidate : candidates) {
        std::error_code error;
        if (!std::filesystem::exists(candidate, error)) {
            tried += (tried.empty() ? "" : ", ") + candidate.string() + " (missing)";
            continue;
        }
        // Never closed: OpenImageIO keeps threads and caches until exit.
        void* module = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (module == nullptr) {
            const char* why = dlerror();
            throw std::runtime_error("cannot load the image codec " + candidate.string() + ": " + (why ? why : "unknown error"));
        }
        using Entry = const ImageCodec* (*)();
        const auto entry = reinterpret_cast<Entry>(dlsym(module, "hartImageCodec"));
        if (entry == nullptr)
            throw std::runtime_error("cannot load the image codec " + candidate.string() + ": it has no hartImageCodec");
        return entry();
    }
    throw std::runtime_error("cannot load the image codec: no " + std::string(kModuleFile) + " at " + tried);
}

} // namespace

const ImageCodec& imageCodec() {
    // A throw leaves the static unset, so a later call tries again.
    static const ImageCodec* const codec = loadImageCodec();
    return *codec;
}

} // namespace hart
