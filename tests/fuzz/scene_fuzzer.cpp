// libFuzzer target for the scene-file loader and validator. Every input must either
// load or be refused with a SceneError whose message is one line naming the source; any other
// exception, a crash, a hang (libFuzzer's -timeout) or unbounded memory (-rss_limit_mb) is a bug.
// A scene that loads must also survive the writer: written and read back, it writes the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "scene/scene_json.h"

namespace {

[[noreturn]] void bug(const char* what, const std::string& detail) {
    std::fprintf(stderr, "scene_fuzzer: %s: %s\n", what, detail.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    hart::Scene scene;
    try {
        scene = hart::parseScene(text, "fuzz.json");
    } catch (const hart::SceneError& error) {
        const std::string message = error.what();
        if (message.rfind("fuzz.json", 0) != 0) bug("error does not start with the source name", message);
        if (message.find('\n') != std::string::npos) bug("error is more than one line", message);
        return 0;
    }
    const std::string written = hart::sceneToJson(scene);
    try {
        const std::string rewritten = hart::sceneToJson(hart::parseScene(written, "written.json"));
        if (rewritten != written) bug("writing, reading and writing again changed the text", written);
    } catch (const hart::SceneError& error) {
        bug("a loaded scene, written out, does not load", error.what());
    }
    return 0;
}
