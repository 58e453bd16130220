// `hart bench`'s plots: tools/bench_report.py --plots-only run on the output folder once the cases
// are done. hart writes report.md itself (measure/bench_report.h); the plots need matplotlib, so
// they are made when a python3 and the script are there, and otherwise skipped with the reason.
// The script is the one in the source folder hart was built from (HART_SOURCE_DIR, set at build
// time: the executable in build/ beside its repository); the python3 is the one $HART_PYTHON
// names, else /usr/bin/python3 (Debian's python3-matplotlib, which a pyenv or venv python3 on PATH
// may lack), else python3 on PATH.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hart {

struct BenchPlots {
    std::vector<std::string> files; // written into DIR/plots/, in the script's order
    std::string skipped;            // why there are none: python3, the script or matplotlib absent
    std::string failed;             // or the script's failure
};

BenchPlots makeBenchPlots(const std::filesystem::path& outDir);

// The script hart runs, and the python3 it runs it with ("" when there is none; then `why` says so).
std::filesystem::path benchReportScript();
std::string benchReportPython(std::string& why);

} // namespace hart
