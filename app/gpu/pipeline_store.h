// Pipelines kept for as long as their device, under a key their maker chooses. hart bench makes
// a renderer for each case and hart-demo one for each scene it shows, and each would otherwise
// build again the variants the last one built: on lavapipe a pipeline takes 0.25-0.55 s to create
// even when Mesa's shader cache holds its machine code (the SPIR-V translation and NIR passes run
// every time, and a VkPipelineCache did not shorten them).
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include <vulkan/vulkan_raii.hpp>

namespace hart {

class PipelineStore {
public:
    // The pipeline stored under `key`, made by `make` the first time it is asked for. A key names
    // everything the pipeline depends on but its layout, which must be compatible (identically
    // defined) with every layout its users bind with. Safe from any thread: hart-demo prepares a
    // scene (its `--bounds auto` renders) beside the frames; one creation runs at a time. The
    // reference stays valid for the store's lifetime.
    const vk::raii::Pipeline& get(const std::string& key, const std::function<vk::raii::Pipeline()>& make);

    // How many pipelines it holds.
    std::size_t size() const;

private:
    mutable std::mutex mutex;
    std::map<std::string, vk::raii::Pipeline> pipelines;
};

// A key for PipelineStore::get: the pipeline's name and the values it is specialised by.
std::string pipelineKey(std::string_view name, std::initializer_list<std::uint32_t> values);

} // namespace hart
