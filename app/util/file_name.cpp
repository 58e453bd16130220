#include "util/file_name.h"

#include <algorithm>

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

std::string sequenceFileName(const std::string& stem, unsigned index, unsigned count) {
    const std::string digits = std::to_string(index);
    const std::size_t width = std::max<std::size_t>(4, count > 0 ? std::to_string(count - 1).size() : 0);
    return stem + "_" + std::string(width - std::min(width, digits.size()), '0') + digits + ".png";
}

} // namespace hart
