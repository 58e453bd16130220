#include "util/file_name.h"

namespace hart {

std::string fileNamePart(const std::string& name) {
    std::string out = name;
    for (char& c : out) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
        if (!safe) c = '_';
    }
    if (out.find_first_not_of('.') == std::string::npos) out = "_" + out;
    return out;
}

} // namespace hart
