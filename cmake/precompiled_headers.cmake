# Precompiled headers. The third-party headers the renderer's files include take longer to parse
# than most of those files take to compile (parsed alone, with hart's flags, on a 2-core CI
# machine: Vulkan-Hpp's RAII header 13 s, nlohmann/json 5 s, GoogleTest 5 s), so each build tree
# parses them once: hart_precompiled_headers compiles them, the targets whose files include
# Vulkan-Hpp reuse that, and hart_tests compiles its own with GoogleTest added. Reading one back
# still costs a file about 2.4 s, so the small files of the layers without Vulkan (util, options,
# scene, measure, scenegen, tools) go without. CLI11 stays out: its validators are objects that
# every file including it builds (8 s), so only the files that add flags include it, and headers
# name its classes through util/cli_forward.h. A file still includes what it uses:
# -DHART_PRECOMPILED_HEADERS=OFF builds without, and the fuzzer's build (tests/fuzz) never uses them.
option(HART_PRECOMPILED_HEADERS "Parse the common third-party headers once per build tree" ON)

set(HART_PRECOMPILED_HEADER_LIST
  <vulkan/vulkan_raii.hpp> <nlohmann/json.hpp> <glm/glm.hpp>
  <algorithm> <array> <chrono> <cmath> <cstdint> <filesystem> <functional> <map> <memory>
  <optional> <span> <sstream> <stdexcept> <string> <string_view> <vector>)

if(HART_PRECOMPILED_HEADERS)
  add_library(hart_precompiled_headers OBJECT ${CMAKE_CURRENT_LIST_DIR}/precompiled_headers.cpp)
  # The same definitions and warnings as the targets that reuse it: GCC ignores a precompiled
  # header built with other settings (silently, so a mismatch costs time, never correctness).
  target_link_libraries(hart_precompiled_headers PRIVATE hart_common hart_warnings Vulkan::Vulkan glm::glm
                        nlohmann_json::nlohmann_json)
  target_precompile_headers(hart_precompiled_headers PRIVATE ${HART_PRECOMPILED_HEADER_LIST})
endif()

# hart_reuse_precompiled_headers(TARGET...): TARGETs reuse hart_precompiled_headers.
function(hart_reuse_precompiled_headers)
  if(HART_PRECOMPILED_HEADERS)
    foreach(target IN LISTS ARGN)
      target_precompile_headers(${target} REUSE_FROM hart_precompiled_headers)
    endforeach()
  endif()
endfunction()

# hart_precompile_headers(TARGET HEADER...): TARGET gets its own, of the common list and HEADERs.
function(hart_precompile_headers target)
  if(HART_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${HART_PRECOMPILED_HEADER_LIST} ${ARGN})
  endif()
endfunction()
