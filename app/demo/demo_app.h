// hart-demo's loop, the frame in one place: input, the overlay's controls, the trace, the blit to
// the window. Everything slow (loading, bound estimation, BVH builds) runs on SceneBuilder's
// thread; the frame only swaps in what it finished.
#pragma once

#include "demo/demo_options.h"

namespace hart {

// Returns the exit status; throws std::runtime_error (one line) on errors.
int runDemo(const DemoOptions& options);

} // namespace hart
