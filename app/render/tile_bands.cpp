#include "render/tile_bands.h"

#include <algorithm>

#include "shaders/gpu_types.h"

namespace hart {

static_assert(gpu::kTraceTileSize % gpu::kTileListPatchSize == 0, "a band of whole trace workgroups holds whole patches");

TileBands planTileBands(std::uint32_t width, std::uint32_t height, std::uint64_t budgetBytes) {
    constexpr std::uint32_t kPatchRowsPerTileRow = gpu::kTraceTileSize / gpu::kTileListPatchSize;
    const std::uint64_t patchesPerRow = std::max<std::uint64_t>(1, (std::uint64_t{width} + gpu::kTileListPatchSize - 1) / gpu::kTileListPatchSize);
    const std::uint64_t bytesPerTileRow = kPatchRowsPerTileRow * patchesPerRow * sizeof(gpu::GpuTileList);
    const std::uint64_t tileRows = std::max<std::uint64_t>(1, (std::uint64_t{height} + gpu::kTraceTileSize - 1) / gpu::kTraceTileSize);
    const std::uint64_t fitting = std::clamp<std::uint64_t>(budgetBytes / bytesPerTileRow, 1, tileRows);
    const std::uint64_t count = (tileRows + fitting - 1) / fitting;
    const std::uint64_t tileRowsPerBand = (tileRows + count - 1) / count;
    return TileBands{.rowsPerBand = static_cast<std::uint32_t>(tileRowsPerBand * gpu::kTraceTileSize),
                     .count = static_cast<std::uint32_t>(count),
                     .bufferBytes = tileRowsPerBand * bytesPerTileRow};
}

} // namespace hart
