// A progress line for a step that may take seconds (loading a scene of a million objects,
// building its BVH): nothing when the step ends within about a second, else, a second in,
//   hart: loading big.json ...
// and when it ends
//   hart: loading big.json: done in 4.2 s
// so a long wait is never silent and a short one prints nothing. The wait runs on a thread of
// its own, since the step itself (a parser, a builder) cannot stop to report.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace hart {

class SlowStepNotice {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::chrono::milliseconds kDefaultDelay{1000};

    // what: the step, as the line says it ("loading big.json"); prefix: the executable's ("hart").
    SlowStepNotice(std::string prefix, std::string what, std::FILE* stream = stderr, std::chrono::milliseconds delay = kDefaultDelay);
    ~SlowStepNotice(); // ends the step: its "done" line if the first was written
    SlowStepNotice(const SlowStepNotice&) = delete;
    SlowStepNotice& operator=(const SlowStepNotice&) = delete;

    double elapsedMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

private:
    std::string prefix;
    std::string what;
    std::FILE* stream;
    Clock::time_point start = Clock::now();
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    bool announced = false;
    std::thread waiter;
};

} // namespace hart
