// How the tiled path splits an image into bands of rows whose tile lists fit the list buffer.
#include <cstdint>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "shaders/gpu_types.h"
#include "render/tile_bands.h"

namespace hart {
namespace {

constexpr std::uint64_t kListBytes = sizeof(gpu::GpuTileList);

// Bands of whole trace workgroups that cover the image, none empty, within the buffer they plan.
void expectCovers(const TileBands& bands, std::uint32_t width, std::uint32_t height) {
    EXPECT_EQ(bands.rowsPerBand % gpu::kTraceTileSize, 0u);
    EXPECT_GE(std::uint64_t{bands.rowsPerBand} * bands.count, height);
    EXPECT_LT(std::uint64_t{bands.rowsPerBand} * (bands.count - 1), height); // the last band is not empty
    const std::uint64_t patchesPerRow = (width + gpu::kTileListPatchSize - 1) / gpu::kTileListPatchSize;
    EXPECT_EQ(bands.bufferBytes, bands.rowsPerBand / gpu::kTileListPatchSize * patchesPerRow * kListBytes);
}

TEST(TileBands, ThePaperResolutionFitsOneBand) {
    const TileBands bands = planTileBands(600, 600, kTileListBudgetBytes);
    expectCovers(bands, 600, 600);
    EXPECT_EQ(bands.count, 1u);
    EXPECT_EQ(bands.bufferBytes, 150u * 150u * kListBytes); // 150 x 150 patches of 4x4
}

TEST(TileBands, LargeImagesSplitWithinTheBudget) {
    for (const auto& [width, height] : {std::pair{1920u, 1080u}, std::pair{3840u, 2160u}, std::pair{16384u, 16384u}, std::pair{16384u, 1u}}) {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        const TileBands bands = planTileBands(width, height, kTileListBudgetBytes);
        expectCovers(bands, width, height);
        EXPECT_LE(bands.bufferBytes, kTileListBudgetBytes);
    }
    EXPECT_GT(planTileBands(3840, 2160, kTileListBudgetBytes).count, 10u);
}

// Balanced: 100 rows of workgroups at a budget of 40 rows are 3 bands of 34 rows, not 40, 40, 20.
TEST(TileBands, BandsAreBalanced) {
    const std::uint64_t rowBytes = 2 * 25 * kListBytes; // one row of 8x8 workgroups, 100 pixels wide
    const TileBands bands = planTileBands(100, 800, 40 * rowBytes);
    expectCovers(bands, 100, 800);
    EXPECT_EQ(bands.count, 3u);
    EXPECT_EQ(bands.rowsPerBand, 34u * gpu::kTraceTileSize);
}

// A budget below one row of workgroups still traces, one row per band, over the budget.
TEST(TileBands, ATinyBudgetGivesOneWorkgroupRowPerBand) {
    const TileBands bands = planTileBands(101, 203, 1);
    expectCovers(bands, 101, 203);
    EXPECT_EQ(bands.rowsPerBand, gpu::kTraceTileSize);
    EXPECT_EQ(bands.count, 26u);
}

} // namespace
} // namespace hart
