// Statistics of a run of frame times: the paper's 5%-trimmed mean, and order statistics.
#pragma once

#include <span>
#include <string>

namespace hart {

struct FrameStatistics {
    std::size_t frames = 0;
    double trimmedMean = 0.0; // mean after dropping the lowest and highest 5% (the paper's statistic)
    double median = 0.0;
    double p5 = 0.0;          // percentiles by linear interpolation between order statistics
    double p95 = 0.0;
    double min = 0.0;
    double max = 0.0;
    double mean = 0.0;
};

// The paper sorts the frame times and removes floor(5% of n) from each end before averaging.
FrameStatistics frameStatistics(std::span<const double> times);

// Milliseconds as hart bench prints them, the same as tools/bench_report.py's tables: three
// decimals below 10 ms, two below 100, one above (0.412, 12.34, 123.4).
std::string formatMs(double ms);

// "median 12.34 ms [p5 12.01, p95 13.50], 40 frames": how hart bench's lines sum up a timing.
std::string formatFrameSummary(const FrameStatistics& statistics);

} // namespace hart
