# The scene-file fuzzer (tools/run-fuzz.sh builds and runs it): libFuzzer needs clang, so it is
# its own build tree, configured with -DHART_FUZZ=ON. The loader's sources are compiled into the
# target itself so that libFuzzer's coverage instrumentation sees them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HART_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
add_executable(hart_scene_fuzzer
  scene_fuzzer.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/json_document.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/scene_json_read.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/scene_json_write.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/primitive_table.cpp
  ${PROJECT_SOURCE_DIR}/app/util/text_file.cpp
  ${PROJECT_SOURCE_DIR}/app/util/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/app/util/message_text.cpp
  ${PROJECT_SOURCE_DIR}/app/util/suggest.cpp            # "did you mean" in its refusals
  ${PROJECT_SOURCE_DIR}/app/scene/object_transform.cpp  # the reader checks each object's extent
  ${PROJECT_SOURCE_DIR}/app/scene/primitive_extent.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/csg.cpp)              # groups: their bounds, limits and names
target_include_directories(hart_scene_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR})
target_compile_options(hart_scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(hart_scene_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(hart_scene_fuzzer PRIVATE glm::glm nlohmann_json::nlohmann_json hart_warnings)
