# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.21)
project(illum VERSION 0.1.0 LANGUAGES C CXX)

option(ILLUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ILLUM_BUILD_TESTS "Build the test suite" ON)
option(ILLUM_FUZZ "Build the libFuzzer target (clang only; see scripts/fuzz)" OFF)
set(ILLUM_WITH_OSMESA AUTO CACHE STRING "Build the OSMesa fallback: AUTO, ON or OFF")
set_property(CACHE ILLUM_WITH_OSMESA PROPERTY STRINGS AUTO ON OFF)
set(ILLUM_WITH_OPENEXR AUTO CACHE STRING "Build `--format exr` with OpenEXR: AUTO, ON or OFF")
set_property(CACHE ILLUM_WITH_OPENEXR PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Everything comes from Debian 12 packages; scripts/setup installs them.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
if(NOT ILLUM_FUZZ)
  find_package(TinyGLTF REQUIRED)
endif()
# The JSON pre-check of scenes (scene/gltf_guard.cpp); header-only.
find_package(nlohmann_json 3.10 REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(LIBJPEG REQUIRED IMPORTED_TARGET libjpeg)  # glTF base colour textures
find_package(PNG REQUIRED)  # reading frames for `illum compare`
find_package(Threads REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# Debian's libimgui-dev ships the GLFW and OpenGL 3 backends as sources among its examples.
find_path(ILLUM_IMGUI_BACKENDS imgui_impl_glfw.cpp
          PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED NO_DEFAULT_PATH)
if(NOT ILLUM_WITH_OSMESA STREQUAL "OFF")
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  if(NOT OSMESA_FOUND AND ILLUM_WITH_OSMESA STREQUAL "ON")
    message(FATAL_ERROR "ILLUM_WITH_OSMESA=ON but libOSMesa was not found")
  endif()
endif()
# Float frames (`illum render --format exr`); Debian's libopenexr-dev, in scripts/setup's run
# set. Optional, so a machine without it still builds: the format then says it is missing.
if(NOT ILLUM_WITH_OPENEXR STREQUAL "OFF")
  find_package(OpenEXR 3 CONFIG QUIET)
  if(NOT OpenEXR_FOUND AND ILLUM_WITH_OPENEXR STREQUAL "ON")
    message(FATAL_ERROR "ILLUM_WITH_OPENEXR=ON but OpenEXR was not found")
  endif()
endif()

add_library(illum_warnings INTERFACE)
target_compile_options(illum_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
# The builds CI runs (release, asan, fuzz) fail on any warning: a warning printed in every
# build is one nobody reads. Off by default, so an untested compiler does not stop a user.
option(ILLUM_WERROR "Treat warnings as errors" OFF)
if(ILLUM_WERROR)
  target_compile_options(illum_warnings INTERFACE -Werror)
endif()
if(ILLUM_SANITIZE)
  # ILLUM_SANITIZED: what gcc says with __SANITIZE_ADDRESS__ and clang 14 does not.
  target_compile_definitions(illum_warnings INTERFACE ILLUM_SANITIZED=1)
  target_compile_options(illum_warnings INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(illum_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(ILLUM_FUZZ)
  # Every target is instrumented for coverage and checked by ASan and UBSan.
  target_compile_options(illum_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(illum_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(app)
if(ILLUM_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(ILLUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
