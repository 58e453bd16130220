# hart_util: files, messages and images, with no renderer in them: every executable links it,
# hart-imgdiff included.
add_library(hart_util STATIC atomic_file.cpp bitmap_font.cpp build_info.cpp command_line.cpp file_name.cpp image_codec.cpp image_io.cpp message_text.cpp slow_step.cpp suggest.cpp text_file.cpp usage_error.cpp)
target_include_directories(hart_util PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hart_util PUBLIC hart_common nlohmann_json::nlohmann_json CLI11::CLI11 ${CMAKE_DL_LIBS} PRIVATE hart_warnings Threads::Threads)

# libhart_image_codec.so: image files over OpenImageIO, in a module hart_util loads on the first
# image read or written (image_codec.h says why), so no executable links OpenImageIO itself. It is
# built beside the executables, where the loader looks first, and hart_util is built after it.
add_library(hart_image_codec MODULE image_codec_oiio.cpp)
target_link_libraries(hart_image_codec PRIVATE hart_common hart_warnings PkgConfig::OIIO)
set_target_properties(hart_image_codec PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(hart_util PRIVATE HART_IMAGE_CODEC_BUILD_PATH="$<TARGET_FILE:hart_image_codec>")
add_dependencies(hart_util hart_image_codec)
# The commit is taken at every build, not once at configure time (cmake/write_git_commit.cmake).
add_custom_target(hart_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/write_git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
  COMMENT "Recording the git commit"
  VERBATIM)
add_dependencies(hart_util hart_git_commit)
