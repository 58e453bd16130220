#include "measure/frame_statistics.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

namespace hart {
namespace {

// Linear interpolation between closest ranks (the "R-7" definition numpy uses by default).
double percentile(const std::vector<double>& sorted, double fraction) {
    const double rank = fraction * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(rank);
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (rank - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

} // namespace

FrameStatistics frameStatistics(std::span<const double> times) {
    FrameStatistics s;
    s.frames = times.size();
    if (times.empty()) return s;
    std::vector<double> sorted(times.begin(), times.end());
    std::sort(sorted.begin(), sorted.end());
    const std::size_t trim = sorted.size() / 20;
    const auto kept = static_cast<double>(sorted.size() - 2 * trim);
    s.trimmedMean = std::accumulate(sorted.begin() + static_cast<std::ptrdiff_t>(trim),
                                    sorted.end() - static_cast<std::ptrdiff_t>(trim), 0.0) / kept;
    s.median = percentile(sorted, 0.5);
    s.p5 = percentile(sorted, 0.05);
    s.p95 = percentile(sorted, 0.95);
    s.min = sorted.front();
    s.max = sorted.back();
    s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    return s;
}

std::string formatMs(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, ms >= 100.0 ? "%.1f" : ms >= 10.0 ? "%.2f" : "%.3f", ms);
    return text;
}

std::string formatFrameSummary(const FrameStatistics& s) {
    return "median " + formatMs(s.median) + " ms [p5 " + formatMs(s.p5) + ", p95 " + formatMs(s.p95) + "], " + std::to_string(s.frames) + " frames";
}

} // namespace hart
