// Writes that never leave a half-written file: write a temporary beside the target, then rename.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace hart {

// Writes bytes to path atomically. Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// Calls writeTo(temporaryPath) and renames the result onto path; removes the temporary if
// writeTo throws. For writers that insist on opening the file themselves (OpenImageIO).
void replaceFileAtomically(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path&)>& writeTo);

} // namespace hart
