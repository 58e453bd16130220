#include "util/slow_step.h"

namespace hart {

SlowStepNotice::SlowStepNotice(std::string prefixText, std::string whatText, std::FILE* out, std::chrono::milliseconds delay)
    : prefix(std::move(prefixText)), what(std::move(whatText)), stream(out) {
    waiter = std::thread([this, delay] {
        std::unique_lock lock(mutex);
        if (finished.wait_for(lock, delay, [this] { return done; })) return;
        std::fprintf(stream, "%s: %s ...\n", prefix.c_str(), what.c_str());
        std::fflush(stream);
        announced = true;
    });
}

SlowStepNotice::~SlowStepNotice() {
    {
        const std::lock_guard lock(mutex);
        done = true;
    }
    finished.notify_one();
    waiter.join();
    if (announced) {
        std::fprintf(stream, "%s: %s: done in %.1f s\n", prefix.c_str(), what.c_str(), elapsedMs() / 1000.0);
        std::fflush(stream);
    }
}

} // namespace hart
