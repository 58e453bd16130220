// Notices that a file changed on disk by polling its modification time and size: no inotify, so it
// works on every file system and with editors that save by replacing the file.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>

namespace hart {

class FileWatch {
public:
    using Clock = std::chrono::steady_clock;

    // The file's state now is the baseline; it is looked at again at most once per interval.
    FileWatch(std::filesystem::path path, Clock::duration interval);

    // True once for each change seen since the last true (also when the file disappears or comes back).
    bool changed(Clock::time_point now);

    const std::filesystem::path& path() const { return watched; }

private:
    struct Stamp {
        bool exists = false;
        std::filesystem::file_time_type time{};
        std::uintmax_t size = 0;
        bool operator==(const Stamp&) const = default;
    };
    Stamp stamp() const;

    std::filesystem::path watched;
    Clock::duration interval;
    Clock::time_point nextLook;
    Stamp last;
};

} // namespace hart
