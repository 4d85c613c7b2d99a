# SPDX-License-Identifier: MIT
# The example hosts of the exported shaders, built as the tests use them. They link nothing of
# illum: each is one C file and examples/common/scene.h (and, for Vulkan, the header illum
# exports).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ILLUM_EXAMPLE_EGL REQUIRED IMPORTED_TARGET egl opengl)
find_package(Vulkan REQUIRED)
find_library(ILLUM_STB stb REQUIRED)  # Debian's libstb-dev: stb_image_write for the PNGs
find_library(ILLUM_MATH m)

add_executable(write_scene common/write_scene.c)
target_link_libraries(write_scene PRIVATE ${ILLUM_MATH})

add_executable(gl33_host gl33/main.c)
target_link_libraries(gl33_host PRIVATE PkgConfig::ILLUM_EXAMPLE_EGL ${ILLUM_STB} ${ILLUM_MATH})

# The uniform block's C struct, as `illum export-shaders --target vulkan` writes it beside the
# shaders: the host fills the block by the layout illum generates, never a copy of it.
set(ILLUM_GENERATED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${ILLUM_GENERATED_SHADERS}/illum_uniforms.h
  COMMAND $<TARGET_FILE:illum> export-shaders --target vulkan --out ${ILLUM_GENERATED_SHADERS}
          > /dev/null
  DEPENDS illum
  COMMENT "illum_uniforms.h from illum export-shaders --target vulkan")
add_executable(vulkan_host vulkan/main.c ${ILLUM_GENERATED_SHADERS}/illum_uniforms.h)
target_include_directories(vulkan_host PRIVATE ${ILLUM_GENERATED_SHADERS})
target_link_libraries(vulkan_host PRIVATE Vulkan::Vulkan ${ILLUM_STB} ${ILLUM_MATH})

foreach(example write_scene gl33_host vulkan_host)
  set_target_properties(${example} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_options(${example} PRIVATE -Wall -Wextra)
endforeach()
