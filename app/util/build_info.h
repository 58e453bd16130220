// What build this is, for results, stats and --version.
#pragma once

#include <string>

namespace hart {

// The git commit the build was made from (short hash, "-dirty" when tracked files differed from
// it, "unknown" outside a git checkout), taken at build time, not at configure time.
const char* gitCommit();

// "VERSION (COMMIT)", for --version.
std::string versionText();

} // namespace hart
