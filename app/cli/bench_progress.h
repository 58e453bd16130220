// `hart bench`'s progress on stderr. Every finished case gets a line of its own that stays:
//   hart bench: [3/12] link-close-box-64x64: median 0.412 ms [p5 0.401, p95 0.433], 120 frames, case 2.3 s
// On a terminal, a status line below those says about how long the run has left and what the
// running case is doing:
//   [4/12] about 25 s left | link-close-box-64x64: timing 41 frames, 0.8 s of 2 s | elapsed 12 s
// it is rewritten in place ("\r", erase to the end of the line) and replaced by
// the case's line when the case finishes. When stderr is not a terminal (a log file, a pipe) only
// the finished cases' lines are written, plain: no carriage returns, no escape sequences.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include "measure/bench_results.h"

namespace hart {

// What each case is timed for: exactly `frames`, or `seconds` and at least `minFrames`.
struct BenchTiming {
    double seconds = 0.0;
    unsigned minFrames = 1;
    unsigned frames = 0;
};

class BenchProgress {
public:
    using Clock = std::chrono::steady_clock;

    // total: the cases of the plan; done: those an interrupted run had finished already.
    // statusLine: whether to keep a live status line (by default, when the stream is a terminal and
    // TERM is not "dumb").
    BenchProgress(std::size_t total, std::size_t done, BenchTiming timing, std::FILE* stream = stderr);
    BenchProgress(std::size_t total, std::size_t done, BenchTiming timing, std::FILE* stream, bool statusLine);
    ~BenchProgress(); // erases a status line left on the screen (a failure's message comes next)
    BenchProgress(const BenchProgress&) = delete;
    BenchProgress& operator=(const BenchProgress&) = delete;

    void startCase(const std::string& id);
    void phase(const char* what);            // "preparing", "warming up", "counting": shown at once
    void timedFrame(std::size_t frames);     // after each timed frame; redrawn a few times a second
    void finishCase(const BenchRecord& record);

    // The status line (without "\r"), for tests; empty when nothing is running.
    std::string statusText() const;
    // The finished case's permanent line (without the newline).
    std::string finishedText(const BenchRecord& record) const;

    // Erases the status line, if one is shown.
    void clear();

private:
    double remainingSeconds(bool& known) const;
    void draw();

    std::size_t total;
    std::size_t done;
    BenchTiming timing;
    std::FILE* stream;
    bool statusLine;
    bool shown = false;                 // a status line is on the screen
    Clock::time_point runStart = Clock::now();
    double finishedSeconds = 0.0;       // durations of the cases this run finished
    std::size_t finishedHere = 0;
    std::string id;                     // the running case
    std::string what;                   // its phase
    Clock::time_point caseStart;
    Clock::time_point timingStart;
    std::size_t frames = 0;             // timed so far
    Clock::time_point lastDraw;
};

} // namespace hart
