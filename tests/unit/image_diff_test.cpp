// The image comparison behind the golden tests and hart-imgdiff: metrics, threshold, file I/O.
#include "tools/image_diff.h"
#include "temporary_directory.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hart::imgdiff {
namespace {

FloatImage uniformImage(int width, int height, float value) {
    return {.width = width, .height = height,
            .rgb = std::vector<float>(static_cast<std::size_t>(width * height * 3), value)};
}

std::size_t channelIndex(const FloatImage& image, int x, int y, int c) {
    return static_cast<std::size_t>((y * image.width + x) * 3 + c);
}

float& channel(FloatImage& image, int x, int y, int c) { return image.rgb[channelIndex(image, x, y, c)]; }

void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    ASSERT_TRUE(out.good()) << path;
}

// A directory per test and process, since ctest runs tests in parallel processes.
class ImageFileTest : public ::testing::Test {
protected:
    const hart::TemporaryDirectory temporary{"hart_image_diff_test_" +
                                             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
    const std::filesystem::path& directory = temporary.path();
};

TEST(DiffImages, IdenticalImagesHaveZeroDifference) {
    const FloatImage image = uniformImage(5, 3, 0.4f);
    const DiffStats stats = diffImages(image, image, kDefaultPixelThreshold);
    EXPECT_EQ(stats.rmse, 0.0);
    EXPECT_EQ(stats.maxAbs, 0.0);
    EXPECT_EQ(stats.badPixels, 0u);
    EXPECT_EQ(stats.badPixelFraction, 0.0);
    EXPECT_EQ(stats.pixelCount, 15u);
}

TEST(DiffImages, OneChangedPixelGivesHandComputedStats) {
    const FloatImage a = uniformImage(4, 2, 0.5f);
    FloatImage b = a;
    channel(b, 1, 1, 0) = 0.75f; // +0.25 in red
    channel(b, 1, 1, 2) = 0.0f;  // -0.5 in blue
    const DiffStats stats = diffImages(a, b, 0.1f);
    // 8 pixels * 3 channels = 24 values, two of them differ.
    EXPECT_DOUBLE_EQ(stats.rmse, std::sqrt((0.25 * 0.25 + 0.5 * 0.5) / 24.0));
    EXPECT_DOUBLE_EQ(stats.maxAbs, 0.5);
    EXPECT_EQ(stats.badPixels, 1u);
    EXPECT_DOUBLE_EQ(stats.badPixelFraction, 1.0 / 8.0);
    EXPECT_EQ(stats.pixelCount, 8u);
}

TEST(DiffImages, DifferenceEqualToThresholdIsNotBad) {
    const FloatImage a = uniformImage(2, 2, 0.25f);
    FloatImage b = a;
    channel(b, 0, 0, 1) = 0.5f; // differs by exactly 0.25
    EXPECT_EQ(diffImages(a, b, 0.25f).badPixels, 0u);
    EXPECT_EQ(diffImages(a, b, std::nextafter(0.25f, 0.0f)).badPixels, 1u);
}

TEST(DiffImages, AnyChannelAboveThresholdMakesThePixelBadOnce) {
    const FloatImage a = uniformImage(2, 1, 0.0f);
    FloatImage b = a;
    for (int c = 0; c < 3; ++c) channel(b, 1, 0, c) = 1.0f;
    EXPECT_EQ(diffImages(a, b, 0.1f).badPixels, 1u);
}

TEST(DiffImages, SizeMismatchThrowsWithBothSizes) {
    try {
        diffImages(uniformImage(4, 3, 0.0f), uniformImage(4, 2, 0.0f), 0.1f);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("4x3"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("4x2"), std::string::npos) << error.what();
    }
}

TEST(DiffImages, MalformedImageOrThresholdThrows) {
    FloatImage shortBuffer = uniformImage(2, 2, 0.0f);
    shortBuffer.rgb.pop_back();
    EXPECT_THROW(diffImages(shortBuffer, shortBuffer, 0.1f), std::invalid_argument);
    const FloatImage image = uniformImage(2, 2, 0.0f);
    EXPECT_THROW(diffImages(image, image, -0.1f), std::invalid_argument);
    EXPECT_THROW(diffImages(image, image, std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
}

TEST(DiffImages, NanChannelIsABadPixelAndFailsRmseAndMaxAbs) {
    const FloatImage a = uniformImage(2, 2, 0.5f);
    FloatImage b = a;
    channel(b, 0, 0, 0) = std::numeric_limits<float>::quiet_NaN();
    const DiffStats stats = diffImages(a, b, 0.1f);
    EXPECT_EQ(stats.badPixels, 1u);
    // Every honest difference is <= 1, so only NaN can fail a tolerance of 1.
    EXPECT_FALSE(withinTolerance(stats, DiffMetric::Rmse, 1.0));
    EXPECT_FALSE(withinTolerance(stats, DiffMetric::MaxAbs, 1.0));
}

TEST(Metric, ValueAndToleranceUseTheNamedStatistic) {
    const DiffStats stats{.rmse = 0.01, .maxAbs = 0.2, .badPixels = 3, .badPixelFraction = 0.03, .pixelCount = 100};
    EXPECT_EQ(metricValue(stats, DiffMetric::Rmse), 0.01);
    EXPECT_EQ(metricValue(stats, DiffMetric::MaxAbs), 0.2);
    EXPECT_EQ(metricValue(stats, DiffMetric::BadPixels), 0.03);
    EXPECT_TRUE(withinTolerance(stats, DiffMetric::MaxAbs, 0.2)); // equal passes
    EXPECT_FALSE(withinTolerance(stats, DiffMetric::MaxAbs, 0.19));
}

TEST(Metric, NamesParseAndRoundTrip) {
    EXPECT_EQ(parseMetric("rmse"), DiffMetric::Rmse);
    EXPECT_EQ(parseMetric("max_abs"), DiffMetric::MaxAbs);
    EXPECT_EQ(parseMetric("bad_pixels"), DiffMetric::BadPixels);
    EXPECT_EQ(parseMetric("RMSE"), std::nullopt);
    EXPECT_EQ(parseMetric("max-abs"), std::nullopt);
    EXPECT_EQ(parseMetric(""), std::nullopt);
    for (DiffMetric metric : {DiffMetric::Rmse, DiffMetric::MaxAbs, DiffMetric::BadPixels})
        EXPECT_EQ(parseMetric(metricName(metric)), metric);
}

TEST(Metric, DefaultsAreTheGoldenImageOnes) {
    EXPECT_EQ(kDefaultMetric, DiffMetric::BadPixels);
    EXPECT_EQ(kDefaultPixelThreshold, 0.1f);
    EXPECT_EQ(kDefaultBadPixelTolerance, 0.001);
}

TEST(SummaryLine, MatchesTheDocumentedFormat) {
    const DiffStats stats{.rmse = 0.00123, .maxAbs = 0.0392, .badPixels = 3, .badPixelFraction = 7.5e-05,
                          .pixelCount = 40000};
    EXPECT_EQ(summaryLine(stats, DiffMetric::BadPixels, 0.001),
              "rmse 0.00123  max_abs 0.0392  bad_pixels 3/40000 (0.0075%)  -> PASS (bad_pixels 7.5e-05 <= 0.001)");
    EXPECT_EQ(summaryLine(stats, DiffMetric::MaxAbs, 0.01),
              "rmse 0.00123  max_abs 0.0392  bad_pixels 3/40000 (0.0075%)  -> FAIL (max_abs 0.0392 > 0.01)");
}

TEST(DiffVisualization, MarksBadPixelsOverDarkenedGreyOfA) {
    FloatImage a = uniformImage(2, 1, 0.0f);
    channel(a, 0, 0, 0) = 1.0f; // pure red: Rec. 709 luminance 0.2126
    FloatImage b = a;
    channel(b, 1, 0, 1) = 0.5f;
    const FloatImage picture = diffVisualization(a, b, 0.1f);
    ASSERT_EQ(picture.width, 2);
    ASSERT_EQ(picture.height, 1);
    const float grey = picture.rgb[channelIndex(picture, 0, 0, 0)];
    EXPECT_GT(grey, 0.0f);
    EXPECT_LT(grey, 0.2126f); // darker than a's own luminance
    EXPECT_EQ(picture.rgb[1], grey);
    EXPECT_EQ(picture.rgb[2], grey);
    EXPECT_EQ(picture.rgb[3], 1.0f); // the bad pixel is magenta
    EXPECT_EQ(picture.rgb[4], 0.0f);
    EXPECT_EQ(picture.rgb[5], 1.0f);
}

TEST_F(ImageFileTest, WrittenImageReadsBackWithin8BitQuantization) {
    FloatImage gradient{.width = 7, .height = 5, .rgb = {}};
    for (int y = 0; y < gradient.height; ++y)
        for (int x = 0; x < gradient.width; ++x)
            gradient.rgb.insert(gradient.rgb.end(), {static_cast<float>(x) / 6.0f, static_cast<float>(y) / 4.0f,
                                                     static_cast<float>(x + y) / 10.0f});
    const std::filesystem::path path = directory / "gradient.png";
    writeImage(path, gradient);
    const FloatImage readBack = readImage(path);
    ASSERT_EQ(readBack.width, 7);
    ASSERT_EQ(readBack.height, 5);
    // A flipped or transposed image would differ by far more than one 8-bit step.
    EXPECT_LE(diffImages(gradient, readBack, 0.0f).maxAbs, 1.0 / 255.0);
    // Only the target is left: the temporary was renamed, not copied.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory), std::filesystem::directory_iterator()), 1);
}

TEST_F(ImageFileTest, WriteCreatesMissingDirectories) {
    const std::filesystem::path path = directory / "nested" / "diff.png";
    writeImage(path, uniformImage(2, 2, 1.0f));
    EXPECT_EQ(readImage(path).width, 2);
}

TEST_F(ImageFileTest, UnreadablePathThrowsNamingThePath) {
    const std::filesystem::path missing = directory / "missing.png";
    const std::filesystem::path notAnImage = directory / "not_an_image.png";
    writeBytes(notAnImage, {'h', 'e', 'l', 'l', 'o'});
    for (const std::filesystem::path& path : {missing, notAnImage}) {
        try {
            readImage(path);
            FAIL() << "expected std::runtime_error for " << path;
        } catch (const std::runtime_error& error) {
            const std::string message = error.what();
            EXPECT_EQ(message.rfind(path.string() + ": cannot read image: ", 0), 0u) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
    }
}

TEST_F(ImageFileTest, GreyImageExpandsToRgb) {
    const std::filesystem::path path = directory / "grey.pgm";
    writeBytes(path, {'P', '5', '\n', '3', ' ', '1', '\n', '2', '5', '5', '\n', 0, 51, 255});
    const FloatImage image = readImage(path);
    ASSERT_EQ(image.width, 3);
    ASSERT_EQ(image.height, 1);
    const std::vector<float> expected{0.0f, 0.0f, 0.0f, 0.2f, 0.2f, 0.2f, 1.0f, 1.0f, 1.0f};
    ASSERT_EQ(image.rgb.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(image.rgb[i], expected[i]) << i;
}

TEST_F(ImageFileTest, AlphaIsDroppedNotMultipliedIn) {
    // Uncompressed 1x1 32-bit TGA, origin top left; pixel stored as B, G, R, A (half transparent).
    const std::filesystem::path path = directory / "rgba.tga";
    writeBytes(path, {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 32, 0x28, 255, 102, 51, 128});
    const FloatImage image = readImage(path);
    ASSERT_EQ(image.rgb.size(), 3u);
    EXPECT_FLOAT_EQ(image.rgb[0], 0.2f);
    EXPECT_FLOAT_EQ(image.rgb[1], 0.4f);
    EXPECT_FLOAT_EQ(image.rgb[2], 1.0f);
}

} // namespace
} // namespace hart::imgdiff
