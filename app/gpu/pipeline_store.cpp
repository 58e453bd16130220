#include "gpu/pipeline_store.h"

namespace hart {

const vk::raii::Pipeline& PipelineStore::get(const std::string& key, const std::function<vk::raii::Pipeline()>& make) {
    // Held while creating, so two users of one new variant do not both build it; std::map's nodes
    // stay where they are, so references handed out earlier survive later insertions.
    const std::lock_guard lock(mutex);
    auto it = pipelines.find(key);
    if (it == pipelines.end()) it = pipelines.emplace(key, make()).first;
    return it->second;
}

std::size_t PipelineStore::size() const {
    const std::lock_guard lock(mutex);
    return pipelines.size();
}

std::string pipelineKey(std::string_view name, std::initializer_list<std::uint32_t> values) {
    std::string key(name);
    for (const std::uint32_t value : values) key += " " + std::to_string(value);
    return key;
}

} // namespace hart
