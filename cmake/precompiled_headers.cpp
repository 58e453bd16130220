// The translation unit hart_precompiled_headers needs to exist; its precompiled header is the point
// (precompiled_headers.cmake).
