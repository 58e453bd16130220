// Names from scene files turned into parts of the file names hart writes by default.
#pragma once

#include <string>

namespace hart {

// A scene or camera name as a file-name part: anything but [A-Za-z0-9._-] becomes '_', and a name
// of dots alone ("", ".", "..") gets a leading '_', so a name can never point the default output
// elsewhere.
std::string fileNamePart(const std::string& name);

// The index-th image of a sequence of count (0: not known ahead): "<stem>_<index>.png", index
// zero-padded to at least 4 digits and to as many as count - 1 needs, so the files sort in order
// (hart render --orbit, hart-demo's recordings; ffmpeg -i stem_%04d.png reads them).
std::string sequenceFileName(const std::string& stem, unsigned index, unsigned count);

} // namespace hart
