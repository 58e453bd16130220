# hart-demo: the renderer in a GLFW window with an ImGui overlay. Debian's libimgui-dev is one
# static library holding the GLFW and Vulkan backends too (docs/platform.md).
find_package(glfw3 CONFIG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The demo's parts that need no window: hart_tests links them too.
add_library(hart_demo_headless STATIC camera_controller.cpp demo_settings.cpp file_watch.cpp scene_builder.cpp)

target_link_libraries(hart_demo_headless PUBLIC hart_render hart_measure Threads::Threads PRIVATE hart_warnings)

add_executable(hart-demo
  demo_app.cpp
  demo_input.cpp
  demo_main.cpp
  demo_options.cpp
  frame_presenter.cpp
  overlay.cpp
  overlay_panel.cpp
  swapchain.cpp
  uploaded_image.cpp
  window.cpp
)
target_link_libraries(hart-demo PRIVATE hart_demo_headless hart_render CLI11::CLI11 glfw PkgConfig::IMGUI Threads::Threads hart_warnings)
set_target_properties(hart-demo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
