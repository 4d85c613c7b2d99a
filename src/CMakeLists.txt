# SPDX-License-Identifier: MIT
# One target per layer of docs/architecture.md; each links only the layers below it, so a
# lower layer that calls into a higher one does not link (and tests/unit/layers_test.cpp
# checks the include graph against the same table). Only gl and the layers above know GL.

configure_file(core/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/core/version.cpp @ONLY)
add_library(illum_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/core/version.cpp
  core/error.cpp
  core/decimal.cpp
  core/atomic_file.cpp
  core/json_text.cpp
  core/file_read.cpp
  core/output_plan.cpp
  core/process_stats.cpp)
target_include_directories(illum_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum_core PRIVATE illum_warnings)

# Images without GL: PNG encoding (libdeflate) and decoding (libpng), FLIP and `illum compare`,
# so that a comparison never needs a context.
add_library(illum_image STATIC
  image/png.cpp
  image/png_reader.cpp
  image/jpeg_reader.cpp
  image/colormap.cpp
  image/label.cpp
  image/flip.cpp
  image/flip_filters.cpp
  image/compare.cpp
  image/compare_report.cpp
  image/exr.cpp)
target_link_libraries(illum_image PUBLIC illum_core
                      PRIVATE PNG::PNG PkgConfig::LIBDEFLATE PkgConfig::LIBJPEG Threads::Threads
                              illum_warnings)
if(OpenEXR_FOUND)
  # Public: the tests read EXR back with OpenEXR's reader and skip without it.
  target_compile_definitions(illum_image PUBLIC ILLUM_HAVE_OPENEXR)
  target_link_libraries(illum_image PRIVATE OpenEXR::OpenEXR)
endif()
# The filters' inner loops are written to vectorize; -O2 in GCC 12 leaves most of them scalar.
target_compile_options(illum_image PRIVATE $<$<CONFIG:Release>:-O3>)

add_library(illum_lighting STATIC
  lighting/lighting.cpp
  lighting/shading_model.cpp)
target_link_libraries(illum_lighting PUBLIC illum_core glm::glm PRIVATE illum_warnings)

add_library(illum_scene STATIC
  scene/scene.cpp
  scene/shapes.cpp
  scene/default_scene.cpp
  scene/gltf_loader.cpp
  scene/gltf_accessors.cpp
  scene/gltf_reader.cpp
  scene/gltf_materials.cpp
  scene/gltf_guard.cpp
  scene/gltf_bytes.cpp
  scene/json_text.cpp
  scene/gltf_writer.cpp
  scene/lecture_assets.cpp)
if(ILLUM_FUZZ)
  # The parser itself, instrumented, instead of Debian's prebuilt library.
  target_sources(illum_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz/tinygltf_implementation.cpp)
  target_compile_definitions(illum_scene PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
  target_link_libraries(illum_scene PUBLIC illum_lighting PRIVATE illum_image nlohmann_json::nlohmann_json
                        illum_warnings)
else()
  target_link_libraries(illum_scene PUBLIC illum_lighting PRIVATE illum_image TinyGLTF::TinyGLTF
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

# gl/ and headless/: the GL entry points and their owners, and the contexts that load them.
add_library(illum_gl STATIC
  gl/gl.cpp
  gl/program.cpp
  gl/render_target.cpp
  gl/pass_state.cpp
  headless/headless.cpp
  headless/egl_context.cpp
  headless/egl_device.cpp
  headless/egl_surfaceless.cpp
  headless/osmesa.cpp)
target_link_libraries(illum_gl PUBLIC illum_core PRIVATE PkgConfig::EGL illum_warnings)
if(OSMESA_FOUND)
  target_compile_definitions(illum_gl PRIVATE ILLUM_HAVE_OSMESA)
  target_link_libraries(illum_gl PRIVATE PkgConfig::OSMESA)
endif()

# render/: shader assembly, the Renderer, frames of one scene, export, the viewer's present pass.
add_library(illum_render STATIC
  render/shader_library.cpp
  render/playcanvas_form.cpp
  render/export_package.cpp
  render/renderer.cpp
  render/render_job.cpp
  render/golden_check.cpp
  render/golden_manifest.cpp
  render/shader_interface.cpp
  render/phase_timings.cpp
  render/export_shaders.cpp
  render/export_spirv.cpp
  render/video_writer.cpp
  render/presenter.cpp
  ${ILLUM_EMBEDDED_SHADERS})
target_link_libraries(illum_render PUBLIC illum_gl illum_scene illum_image PRIVATE nlohmann_json::nlohmann_json
                      illum_warnings)

# choice/: --max-error, the cheapest program within an error bound, and the measurements
# (timing in alternating frames, the exact analytic sphere) it is calibrated by.
add_library(illum_choice STATIC
  choice/model_choice.cpp
  choice/calibration_cache.cpp
  choice/cost_model.cpp
  choice/scene_fingerprint.cpp
  choice/measure.cpp
  choice/exact_sphere.cpp)
target_link_libraries(illum_choice PUBLIC illum_render PRIVATE illum_warnings)

# bench/: `illum bench`, the lobe studies and the fixed-function peer.
add_library(illum_bench STATIC
  bench/bench.cpp
  bench/lobe_studies.cpp
  bench/fixed_function.cpp
  bench/scene_bench.cpp
  bench/chart.cpp)
target_link_libraries(illum_bench PUBLIC illum_choice PRIVATE illum_warnings)

# batch/: `illum render`'s run: the context, many scenes, shards, --check, --max-error.
add_library(illum_batch STATIC
  batch/render_batch.cpp)
target_link_libraries(illum_batch PUBLIC illum_choice PRIVATE illum_warnings)

# viewer/ and ui/: the window, its input and passes, and the ImGui panel.
add_library(illum_viewer STATIC
  viewer/actions.cpp
  viewer/keys.cpp
  viewer/viewer_app.cpp
  viewer/input.cpp
  viewer/scripted.cpp
  viewer/passes.cpp
  viewer/frame_renderer.cpp
  viewer/recorder.cpp
  viewer/viewer_reads.cpp
  viewer/view_model.cpp
  viewer/overlay.cpp
  viewer/window.cpp
  viewer/orbit_camera.cpp
  viewer/panes.cpp
  ui/settings.cpp
  ui/panel.cpp
  ui/heat_ramp.cpp
  ui/panel_tabs.cpp
  ui/lobe_plot.cpp
  ui/label_fit.cpp
  ui/ui_scale.cpp)
target_link_libraries(illum_viewer PUBLIC illum_choice illum_reference
                      PRIVATE PkgConfig::GLFW illum_imgui_backends illum_warnings)

# Everything, for the executable and the tests.
add_library(illum_all INTERFACE)
target_link_libraries(illum_all INTERFACE illum_batch illum_bench illum_viewer)
# `export-shaders --target vulkan` compiles SPIR-V with Khronos' glslang library (Debian's
# glslang-dev, static); without it that target reports that it is missing.
find_package(glslang CONFIG QUIET)
if(TARGET glslang::glslang AND TARGET glslang::SPIRV)
  target_compile_definitions(illum_render PRIVATE ILLUM_HAVE_GLSLANG)
  target_link_libraries(illum_render PRIVATE glslang::glslang glslang::SPIRV
                        glslang::glslang-default-resource-limits)
  # Debian builds glslang without RTTI, so UBSan's vptr check (which needs the typeinfo of
  # glslang's classes) cannot be linked in the file that uses them.
  if(ILLUM_SANITIZE OR ILLUM_FUZZ)
    set_source_files_properties(render/export_spirv.cpp PROPERTIES COMPILE_OPTIONS
                                -fno-sanitize=vptr)
  endif()
endif()
