// Names from scene files turned into parts of the file names hart writes by default.
#pragma once

#include <string>

namespace hart {

// A scene or camera name as a file-name part: anything but [A-Za-z0-9._-] becomes '_', and a name
// of dots alone ("", ".", "..") gets a leading '_', so a name can never point the default output
// elsewhere.
std::string fileNamePart(const std::string& name);

} // namespace hart
