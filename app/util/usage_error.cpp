#include "util/usage_error.h"

#include <cstdio>
#include <string>

#include "util/message_text.h"

namespace hart {

int printFailure(std::string_view program, std::string_view message, int status) {
    std::fprintf(stderr, "%s\n", printableMessage(std::string(program) + ": " + std::string(message)).c_str());
    return status;
}

} // namespace hart
