// Where the tiled compute path keeps its lists: tile_lists.comp writes, for every 4x4 patch of
// pixels in the current band of rows, the objects the patch's frustum touches (GpuTileList), and
// trace.comp's rays gather from their patch's list. Each declares the buffer with its own access.
#ifndef HART_TILE_LISTS_GLSL
#define HART_TILE_LISTS_GLSL

// The first pixel row past this dispatch's band: nothing at or beyond it is traced or listed
// (the list buffer holds only the band's patches).
uint bandEnd() { return min(frame.sizes.y, frame.band.y); }

// Patches per row of the image.
uint tileListPatchesPerRow() { return (frame.sizes.x + kTileListPatchSize - 1u) / kTileListPatchSize; }

// The list of the patch holding pixel (y from the top of the image); the buffer holds only the
// patches of the band of rows that starts at frame.band.x.
uint tileListIndex(uvec2 pixel) {
    uvec2 cell = uvec2(pixel.x, pixel.y - frame.band.x) / kTileListPatchSize;
    return cell.y * tileListPatchesPerRow() + cell.x;
}

#endif
