#include "demo/file_watch.h"

#include <system_error>
#include <utility>

namespace hart {

FileWatch::FileWatch(std::filesystem::path path, Clock::duration pollInterval)
    : watched(std::move(path)), interval(pollInterval), nextLook(Clock::now() + pollInterval), last(stamp()) {}

FileWatch::Stamp FileWatch::stamp() const {
    std::error_code error;
    Stamp s;
    s.time = std::filesystem::last_write_time(watched, error);
    if (error) return {};
    s.size = std::filesystem::file_size(watched, error);
    if (error) return {};
    s.exists = true;
    return s;
}

bool FileWatch::changed(Clock::time_point now) {
    if (now < nextLook) return false;
    nextLook = now + interval;
    const Stamp current = stamp();
    if (current == last) return false;
    last = current;
    return true;
}

} // namespace hart
