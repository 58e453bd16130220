// The benchmark's statistics against values computed by hand.
#include <vector>

#include <gtest/gtest.h>

#include "measure/frame_statistics.h"

namespace hart {
namespace {

TEST(FrameStatistics, TrimsFivePercentFromEachEnd) {
    // 20 frames: floor(20 / 20) = 1 dropped at each end. Values 1..18 plus outliers 100 and 0.
    std::vector<double> t;
    for (int i = 1; i <= 18; ++i) t.push_back(i);
    t.push_back(100.0);
    t.push_back(0.0);
    const FrameStatistics s = frameStatistics(t);
    EXPECT_EQ(s.frames, 20u);
    EXPECT_DOUBLE_EQ(s.trimmedMean, 9.5); // mean of 1..18
    EXPECT_DOUBLE_EQ(s.min, 0.0);
    EXPECT_DOUBLE_EQ(s.max, 100.0);
    EXPECT_DOUBLE_EQ(s.mean, (171.0 + 100.0) / 20.0);
    // sorted: 0, 1..18, 100; median between ranks 9 and 10 -> (9 + 10) / 2
    EXPECT_DOUBLE_EQ(s.median, 9.5);
    // p5: rank 0.05 * 19 = 0.95 -> 0 + 0.95 * (1 - 0)
    EXPECT_NEAR(s.p5, 0.95, 1e-12);
    // p95: rank 18.05 -> 18 + 0.05 * (100 - 18)
    EXPECT_NEAR(s.p95, 18.0 + 0.05 * 82.0, 1e-9); // 0.95 * 19 is not exact in binary
}

TEST(FrameStatistics, FewerThanTwentyFramesTrimNothing) {
    const std::vector<double> t{3.0, 1.0, 2.0};
    const FrameStatistics s = frameStatistics(t);
    EXPECT_DOUBLE_EQ(s.trimmedMean, 2.0);
    EXPECT_DOUBLE_EQ(s.median, 2.0);
}

TEST(FrameStatistics, FortyFramesTrimTwoEach) {
    std::vector<double> t(40, 5.0);
    t[0] = 1000.0;
    t[1] = 900.0;
    t[2] = -50.0;
    t[3] = -60.0;
    EXPECT_DOUBLE_EQ(frameStatistics(t).trimmedMean, 5.0);
}

TEST(FrameStatistics, EmptyRunIsAllZero) {
    const FrameStatistics s = frameStatistics({});
    EXPECT_EQ(s.frames, 0u);
    EXPECT_DOUBLE_EQ(s.median, 0.0);
}

TEST(FrameStatistics, MillisecondsArePrintedWithThreeOrFourDigits) {
    EXPECT_EQ(formatMs(0.41249), "0.412");
    EXPECT_EQ(formatMs(9.9994), "9.999");
    EXPECT_EQ(formatMs(12.346), "12.35");
    EXPECT_EQ(formatMs(123.46), "123.5");
    EXPECT_EQ(formatMs(2345.0), "2345.0");
}

TEST(FrameStatistics, SummaryGivesMedianSpreadAndFrames) {
    const FrameStatistics s{.frames = 40, .median = 12.346, .p5 = 9.9994, .p95 = 123.46};
    EXPECT_EQ(formatFrameSummary(s), "median 12.35 ms [p5 9.999, p95 123.5], 40 frames");
}

} // namespace
} // namespace hart
