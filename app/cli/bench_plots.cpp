#include "cli/bench_plots.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hart {
namespace {

// What tools/bench_report.py exits with when it cannot import matplotlib.
constexpr int kNoMatplotlibStatus = 3;

bool executable(const std::string& path) { return !path.empty() && ::access(path.c_str(), X_OK) == 0 && !std::filesystem::is_directory(path); }

std::string onPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream folders(path ? path : "");
    for (std::string folder; std::getline(folders, folder, ':');) {
        const std::string candidate = (folder.empty() ? std::string(".") : folder) + "/" + name;
        if (executable(candidate)) return candidate;
    }
    return "";
}

struct ProcessResult {
    std::string error;  // why it could not start ("" when it ran)
    int status = -1;    // its exit status; -1 when a signal ended it
    std::string output; // stdout and stderr together
};

// Runs argv[0] (a path) with stdin from /dev/null and its stdout and stderr captured, and waits.
ProcessResult runProcess(const std::vector<std::string>& argv) {
    ProcessResult result;
    int pipeEnds[2];
    if (::pipe2(pipeEnds, O_CLOEXEC) != 0) {
        result.error = std::strerror(errno);
        return result;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = ::posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipeEnds[1]);
    if (spawned != 0) {
        ::close(pipeEnds[0]);
        result.error = std::strerror(spawned);
        return result;
    }
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(pipeEnds[0], buffer, sizeof buffer);
        if (n > 0) result.output.append(buffer, static_cast<std::size_t>(n));
        else if (n == 0 || errno != EINTR) break;
    }
    ::close(pipeEnds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::string lastLine(const std::string& text) {
    std::string last;
    std::stringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
    }
    return last;
}

} // namespace

std::filesystem::path benchReportScript() { return std::filesystem::path(HART_SOURCE_DIR) / "tools" / "bench_report.py"; }

std::string benchReportPython(std::string& why) {
    if (const char* chosen = std::getenv("HART_PYTHON"); chosen && *chosen) {
        const std::string path = std::string(chosen).find('/') == std::string::npos ? onPath(chosen) : chosen;
        if (executable(path)) return path;
        why = std::string("HART_PYTHON=") + chosen + " is not an executable file";
        return "";
    }
    if (executable("/usr/bin/python3")) return "/usr/bin/python3";
    if (std::string path = onPath("python3"); !path.empty()) return path;
    why = "no python3 (neither /usr/bin/python3 nor python3 on PATH; HART_PYTHON may name one)";
    return "";
}

BenchPlots makeBenchPlots(const std::filesystem::path& outDir) {
    BenchPlots plots;
    const std::filesystem::path script = benchReportScript();
    std::error_code error;
    if (!std::filesystem::is_regular_file(script, error)) {
        plots.skipped = script.string() + " is missing (the source folder hart was built from)";
        return plots;
    }
    const std::string python = benchReportPython(plots.skipped);
    if (python.empty()) return plots;
    const ProcessResult run = runProcess({python, script.string(), outDir.string(), "--plots-only"});
    const std::string command = python + " " + script.string();
    if (!run.error.empty()) {
        plots.skipped = python + " cannot be run: " + run.error;
    } else if (run.status == kNoMatplotlibStatus) {
        plots.skipped = lastLine(run.output) + " (HART_PYTHON may name a python3 that has it)";
    } else if (run.status != 0) {
        const std::string line = lastLine(run.output);
        plots.failed = command + " " + outDir.string() + " --plots-only " + (run.status < 0 ? "was killed" : "exited " + std::to_string(run.status)) +
                       (line.empty() ? "" : ": " + line);
    } else {
        // It names each plot it wrote on a line of its own, "plots/NAME.png".
        std::stringstream lines(run.output);
        for (std::string line; std::getline(lines, line);) {
            if (line.starts_with("plots/") && line.ends_with(".png")) plots.files.push_back(line.substr(6));
        }
    }
    return plots;
}

} // namespace hart
