#include "cli/bench_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include <sys/ioctl.h>
#include <unistd.h>

namespace hart {
namespace {

double secondsBetween(BenchProgress::Clock::time_point a, BenchProgress::Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

std::string printed(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// 4.2 s, 42 s, 4 min 02 s, 1 h 04 min.
std::string duration(double seconds) {
    if (seconds < 9.95) return printed("%.1f s", seconds);
    if (seconds < 59.5) return printed("%.0f s", seconds);
    const long whole = std::lround(seconds);
    char text[64];
    if (whole < 3600) std::snprintf(text, sizeof text, "%ld min %02ld s", whole / 60, whole % 60);
    else std::snprintf(text, sizeof text, "%ld h %02ld min", whole / 3600, (whole % 3600) / 60);
    return text;
}

// Columns of the terminal the stream writes to (80 when it cannot tell).
std::size_t terminalColumns(std::FILE* stream) {
    winsize size{};
    if (::ioctl(::fileno(stream), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 80;
}

constexpr std::string_view kEraseLine = "\r\033[K"; // to the start of the line, then erase it

// A terminal that can take "\r" and erase-to-end-of-line: not one that says it is dumb (an editor's shell).
bool liveTerminal(std::FILE* stream) {
    const char* term = std::getenv("TERM");
    return ::isatty(::fileno(stream)) != 0 && !(term && std::string_view(term) == "dumb");
}

} // namespace

BenchProgress::BenchProgress(std::size_t total_, std::size_t done_, BenchTiming timing_, std::FILE* stream_)
    : BenchProgress(total_, done_, timing_, stream_, liveTerminal(stream_)) {}

BenchProgress::BenchProgress(std::size_t total_, std::size_t done_, BenchTiming timing_, std::FILE* stream_, bool statusLine_)
    : total(total_), done(done_), timing(timing_), stream(stream_), statusLine(statusLine_) {}

BenchProgress::~BenchProgress() { clear(); }

void BenchProgress::startCase(const std::string& caseId) {
    id = caseId;
    caseStart = Clock::now();
    frames = 0;
    phase("preparing");
}

void BenchProgress::phase(const char* phaseName) {
    what = phaseName;
    if (what == "timing") {
        timingStart = Clock::now();
        frames = 0;
    }
    draw();
}

void BenchProgress::timedFrame(std::size_t timedFrames) {
    frames = timedFrames;
    if (statusLine && secondsBetween(lastDraw, Clock::now()) >= 0.1) draw();
}

double BenchProgress::remainingSeconds(bool& known) const {
    known = true;
    const Clock::time_point now = Clock::now();
    const double inCase = secondsBetween(caseStart, now);
    const double meanCase = finishedHere > 0 ? finishedSeconds / static_cast<double>(finishedHere) : 0.0;
    double caseLeft = 0.0;
    if (what == "timing" && frames > 0) {
        const double timed = secondsBetween(timingStart, now);
        const double perFrame = timed / static_cast<double>(frames);
        const auto framesLeft = [&](std::size_t wanted) { return static_cast<double>(wanted > frames ? wanted - frames : 0) * perFrame; };
        caseLeft = timing.frames ? framesLeft(timing.frames) : std::max(timing.seconds - timed, framesLeft(timing.minFrames));
    } else if (what != "counting") { // preparing, warming up, or timing before its first frame
        if (finishedHere > 0) caseLeft = std::max(meanCase - inCase, 0.0);
        else if (!timing.frames) caseLeft = timing.seconds;
        else known = false;          // frames of unknown length
    }
    const std::size_t after = total > done + 1 ? total - done - 1 : 0; // cases after the running one
    const double perCase = finishedHere > 0 ? meanCase : inCase + caseLeft;
    return caseLeft + static_cast<double>(after) * perCase;
}

std::string BenchProgress::statusText() const {
    if (id.empty()) return "";
    // What matters most first: a narrow terminal cuts the end off.
    std::string text = "[" + std::to_string(done + 1) + "/" + std::to_string(total) + "] ";
    bool known = false;
    const double left = remainingSeconds(known);
    if (known) text += "about " + duration(left) + " left | ";
    text += id + ": " + what;
    if (what == "timing") {
        const double timed = secondsBetween(timingStart, Clock::now());
        const std::string n = std::to_string(frames);
        if (timing.frames) text += " " + n + " of " + std::to_string(timing.frames) + " frames";
        else if (timed < timing.seconds || frames >= timing.minFrames) text += " " + n + " frames, " + duration(timed) + " of " + duration(timing.seconds);
        else text += " " + n + " of at least " + std::to_string(timing.minFrames) + " frames, " + duration(timed);
    }
    return text + " | elapsed " + duration(secondsBetween(runStart, Clock::now()));
}

std::string BenchProgress::finishedText(const BenchRecord& r) const {
    return "hart bench: [" + std::to_string(done + 1) + "/" + std::to_string(total) + "] " + r.id + ": " + formatFrameSummary(r.gpu) + ", case " +
           duration(secondsBetween(caseStart, Clock::now()));
}

void BenchProgress::finishCase(const BenchRecord& r) {
    std::string line = finishedText(r);
    finishedSeconds += secondsBetween(caseStart, Clock::now());
    ++finishedHere;
    ++done;
    id.clear();
    if (statusLine) {
        line = std::string(kEraseLine) + line;
    } else {
        // No status line to say how far the run is: each line says it.
        const double meanCase = finishedSeconds / static_cast<double>(finishedHere);
        line += "; elapsed " + duration(secondsBetween(runStart, Clock::now()));
        if (done < total) line += ", about " + duration(meanCase * static_cast<double>(total - done)) + " left";
    }
    std::fprintf(stream, "%s\n", line.c_str());
    std::fflush(stream);
    shown = false;
}

void BenchProgress::draw() {
    if (!statusLine || id.empty()) return;
    std::string text = statusText();
    // One line of the terminal: a line that wraps could not be rewritten in place.
    const std::size_t columns = terminalColumns(stream);
    if (text.size() >= columns) text.resize(columns > 1 ? columns - 1 : 0);
    std::fprintf(stream, "%s%s", std::string(kEraseLine).c_str(), text.c_str());
    std::fflush(stream);
    shown = true;
    lastDraw = Clock::now();
}

void BenchProgress::clear() {
    if (!shown) return;
    std::fprintf(stream, "%s", std::string(kEraseLine).c_str());
    std::fflush(stream);
    shown = false;
}

} // namespace hart
