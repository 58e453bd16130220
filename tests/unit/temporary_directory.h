// A fresh directory for one test: named by the test and this process (ctest runs tests in
// parallel processes, and two build trees may run the same test at once), emptied when made and
// removed however the test ends.
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

namespace hart {

class TemporaryDirectory {
public:
    explicit TemporaryDirectory(const std::string& name)
        : directory(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(directory);
        std::filesystem::create_directories(directory);
    }
    ~TemporaryDirectory() {
        std::error_code ignored; // a destructor must not throw
        std::filesystem::remove_all(directory, ignored);
    }
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

    const std::filesystem::path& path() const { return directory; }

private:
    std::filesystem::path directory;
};

} // namespace hart
