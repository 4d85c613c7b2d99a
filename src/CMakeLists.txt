# SPDX-License-Identifier: MIT
# Dependencies point down: base <- image, base <- lighting <- scene <- reference, and
# illum_core on top, the only target that knows GL. The build enforces it: base, image,
# lighting and scene do not link GL.

add_library(illum_base STATIC
  core/error.cpp
  core/atomic_file.cpp
  core/file_read.cpp
  core/process_stats.cpp)
target_include_directories(illum_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum_base PRIVATE illum_warnings)

# Images without GL: PNG encoding (libdeflate) and decoding (libpng), FLIP and `illum compare`,
# so that a comparison never needs a context.
add_library(illum_image STATIC
  image/png.cpp
  image/png_reader.cpp
  image/colormap.cpp
  image/flip.cpp
  image/flip_filters.cpp
  image/compare.cpp
  image/compare_report.cpp)
target_link_libraries(illum_image PUBLIC illum_base
                      PRIVATE PNG::PNG PkgConfig::LIBDEFLATE Threads::Threads illum_warnings)
# The filters' inner loops are written to vectorize; -O2 in GCC 12 leaves most of them scalar.
target_compile_options(illum_image PRIVATE $<$<CONFIG:Release>:-O3>)

add_library(illum_lighting STATIC
  lighting/lighting.cpp
  lighting/shading_model.cpp)
target_link_libraries(illum_lighting PUBLIC illum_base glm::glm PRIVATE illum_warnings)

add_library(illum_scene STATIC
  scene/scene.cpp
  scene/shapes.cpp
  scene/default_scene.cpp
  scene/gltf_loader.cpp
  scene/gltf_accessors.cpp
  scene/gltf_guard.cpp
  scene/gltf_writer.cpp
  scene/lecture_assets.cpp)
if(ILLUM_FUZZ)
  # The parser itself, instrumented, instead of Debian's prebuilt library.
  target_sources(illum_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz/tinygltf_implementation.cpp)
  target_compile_definitions(illum_scene PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
  target_link_libraries(illum_scene PUBLIC illum_lighting PRIVATE nlohmann_json::nlohmann_json
                        illum_warnings)
else()
  target_link_libraries(illum_scene PUBLIC illum_lighting PRIVATE TinyGLTF::TinyGLTF
                        nlohmann_json::nlohmann_json illum_warnings)
endif()

add_library(illum_reference STATIC
  reference/reference_renderer.cpp
  reference/probe.cpp)
target_link_libraries(illum_reference PUBLIC illum_scene PRIVATE illum_warnings)

# The shaders, embedded in the binary; editing one re-embeds it.
file(GLOB ILLUM_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(ILLUM_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${ILLUM_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${ILLUM_EMBEDDED_SHADERS}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${ILLUM_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders")

# Third-party code, built without illum's warning flags.
add_library(illum_imgui_backends STATIC
  ${ILLUM_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${ILLUM_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(illum_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(illum_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})

add_library(illum_core STATIC
  gl/gl.cpp
  gl/program.cpp
  gl/render_target.cpp
  render/shader_library.cpp
  render/renderer.cpp
  render/render_job.cpp
  render/export_shaders.cpp
  render/video_writer.cpp
  headless/headless.cpp
  headless/egl_context.cpp
  headless/egl_device.cpp
  headless/egl_surfaceless.cpp
  headless/osmesa.cpp
  viewer/actions.cpp
  viewer/keys.cpp
  viewer/viewer_app.cpp
  viewer/input.cpp
  viewer/scripted.cpp
  viewer/passes.cpp
  viewer/overlay.cpp
  viewer/window.cpp
  viewer/orbit_camera.cpp
  viewer/panes.cpp
  ui/settings.cpp
  ui/panel.cpp
  ui/panel_tabs.cpp
  ui/lobe_plot.cpp
  ui/label_fit.cpp
  ui/ui_scale.cpp
  render/presenter.cpp
  bench/bench.cpp
  bench/exact_sphere.cpp
  bench/lobe_studies.cpp
  bench/measure.cpp
  bench/model_choice.cpp
  bench/fixed_function.cpp
  ${ILLUM_EMBEDDED_SHADERS})
target_link_libraries(illum_core
  PUBLIC illum_scene illum_image illum_reference
  PRIVATE PkgConfig::EGL PkgConfig::LIBDEFLATE PkgConfig::GLFW illum_imgui_backends
          illum_warnings)
target_compile_definitions(illum_core PUBLIC ILLUM_VERSION="${PROJECT_VERSION}")
if(OSMESA_FOUND)
  target_compile_definitions(illum_core PRIVATE ILLUM_HAVE_OSMESA)
  target_link_libraries(illum_core PRIVATE PkgConfig::OSMESA)
endif()
