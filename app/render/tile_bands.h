// How the tiled compute path splits an image into bands of rows: the list pass (tile_lists.comp)
// writes one GpuTileList per 4x4 patch of a band into one buffer, and the trace pass reads it
// before the next band's lists overwrite it. Bands bound that buffer (2.5 KiB per patch: a whole
// 4K frame's lists would need 1.24 GiB, past lavapipe's 128 MiB maxStorageBufferRange), and a
// 600x600 frame still fits one band.
#pragma once

#include <cstdint>

namespace hart {

// The list buffer's default size limit; the renderer also keeps it within maxStorageBufferRange.
inline constexpr std::uint64_t kTileListBudgetBytes = std::uint64_t{64} << 20;

struct TileBands {
    std::uint32_t rowsPerBand = 0; // pixel rows, a multiple of kTraceTileSize; the last band may be shorter
    std::uint32_t count = 0;       // bands covering the image
    std::uint64_t bufferBytes = 0; // the list buffer one band needs
};

// Bands as tall as budgetBytes allows, balanced so that no band is much shorter than the others,
// and never shorter than one row of trace workgroups (a wide image may then exceed the budget:
// 20 MiB at 16384 pixels). A zero width or height plans one band of one row of workgroups.
TileBands planTileBands(std::uint32_t width, std::uint32_t height, std::uint64_t budgetBytes);

} // namespace hart
