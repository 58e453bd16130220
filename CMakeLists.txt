cmake_minimum_required(VERSION 3.25)
project(hart VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(HART_WERROR "Treat compiler warnings as errors" OFF)
option(HART_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HART_FUZZ "Build the libFuzzer scene-file fuzzer (clang; tools/run-fuzz.sh)" OFF)

# Every target links hart_warnings (vk-bootstrap's pattern): one place for the warning policy.
add_library(hart_warnings INTERFACE)
target_compile_options(hart_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow)
if(HART_WERROR)
  target_compile_options(hart_warnings INTERFACE -Werror)
endif()
if(HART_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO's CMake config names /usr/include/opencv4, absent without OpenCV: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Git commit, recorded in stats and benchmark results.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE HART_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT HART_GIT_COMMIT)
  set(HART_GIT_COMMIT unknown)
endif()

add_subdirectory(shaders)
add_subdirectory(app)
add_subdirectory(tools)
add_subdirectory(scenegen)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(HART_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
