// CLI11's classes by name only, for headers that pass them by reference: CLI/CLI.hpp costs each
// file that includes it about 11 s to compile (its validators are objects built in every such
// file), so only the files that add flags include it.
#pragma once

namespace CLI {
class App;
class ParseError;
} // namespace CLI
