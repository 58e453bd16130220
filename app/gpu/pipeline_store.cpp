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

} // namespace hart
