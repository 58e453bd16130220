#include "util/build_info.h"

#include "git_commit.h" // generated at every build (cmake/write_git_commit.cmake)

namespace hart {

const char* gitCommit() { return HART_GIT_COMMIT; }

std::string versionText() { return std::string(HART_VERSION) + " (" + gitCommit() + ")"; }

} // namespace hart
