# SPDX-License-Identifier: MIT
# Three tiers: unit (no GL), gl (a real headless context), cli (the illum binary as users
# run it). Test data is found through paths configured here, never through "../".
find_package(GTest REQUIRED)
find_program(ILLUM_GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(ILLUM_NODE node REQUIRED)
find_program(ILLUM_SPIRV_VAL spirv-val REQUIRED)  # SPIRV-Tools: the exported SPIR-V is valid
find_program(ILLUM_GLSLC glslc REQUIRED)  # shaderc's glslc: the Vulkan programs, -Werror
find_program(ILLUM_XMLLINT xmllint REQUIRED)  # libxml2-utils: the JUnit files against a schema
include(GoogleTest)

# stb_image decodes the frames tests check: a decoder that is not illum's (Debian's libstb-dev).
find_library(ILLUM_STB_LIBRARY stb REQUIRED)
add_library(illum_test_support STATIC support/test_support.cpp support/generated_docs.cpp)
target_include_directories(illum_test_support PUBLIC support)
target_link_libraries(illum_test_support PUBLIC illum_all GTest::gtest PNG::PNG
                      ${ILLUM_STB_LIBRARY} PRIVATE illum_warnings)
target_compile_definitions(illum_test_support PUBLIC
  ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ILLUM_EXECUTABLE="$<TARGET_FILE:illum>"
  ILLUM_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
  ILLUM_GLSLANG_VALIDATOR="${ILLUM_GLSLANG_VALIDATOR}"
  ILLUM_SPIRV_VAL="${ILLUM_SPIRV_VAL}"
  ILLUM_GLSLC="${ILLUM_GLSLC}"
  ILLUM_NODE="${ILLUM_NODE}")
if(OSMESA_FOUND)
  target_compile_definitions(illum_test_support PUBLIC ILLUM_HAVE_OSMESA)
endif()

# The generated mutants of scripts/mutate --generated (tests/mutation/).
add_library(illum_mutant_generator STATIC mutation/mutant_generator.cpp)
target_include_directories(illum_mutant_generator PUBLIC mutation)
target_link_libraries(illum_mutant_generator PRIVATE illum_warnings)
add_executable(mutant_gen mutation/mutant_gen_main.cpp)
target_link_libraries(mutant_gen PRIVATE illum_mutant_generator illum_warnings)

add_executable(unit_tests
  unit/lighting_test.cpp
  unit/options_test.cpp
  unit/option_table_test.cpp
  unit/gltf_schema_test.cpp
  unit/gltf_import_test.cpp
  unit/gltf_texture_test.cpp
  unit/hostile_input_test.cpp
  unit/layers_test.cpp
  unit/png_test.cpp
  unit/flip_test.cpp
  unit/compare_test.cpp
  unit/shader_library_test.cpp
  unit/reference_renderer_test.cpp
  unit/model_choice_test.cpp
  unit/scene_fingerprint_test.cpp
  unit/docs_figures_test.cpp
  unit/unit_size_test.cpp
  unit/settings_test.cpp
  unit/panes_test.cpp
  unit/view_model_test.cpp
  unit/chart_test.cpp
  unit/actions_test.cpp
  unit/panel_fit_test.cpp
  unit/probe_test.cpp
  unit/glsl_twins_test.cpp
  support/glsl_signatures.cpp
  unit/ci_render_test.cpp
  unit/mutant_generator_test.cpp
  unit/process_stats_test.cpp
  unit/measure_test.cpp
  unit/messages_test.cpp
  unit/docs_mutation_test.cpp
  unit/orbit_camera_test.cpp)
target_link_libraries(unit_tests PRIVATE illum_cli illum_reference illum_test_support
                      illum_mutant_generator GTest::gtest_main PkgConfig::IMGUI
                      PkgConfig::LIBJPEG illum_warnings)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 30)

add_executable(gl_tests
  gl/gl_main.cpp
  gl/exact_frames_test.cpp
  gl/golden_test.cpp
  gl/long_run_test.cpp
  gl/glsl_twins_test.cpp
  gl/model_choice_test.cpp
  gl/heat_ramp_test.cpp
  stability/stability_test.cpp
  stability/accepted_extremes_test.cpp
  stability/failure_figures_test.cpp
  support/gl_support.cpp
  support/glsl_signatures.cpp
  support/test_scenes.cpp)
target_link_libraries(gl_tests PRIVATE illum_reference illum_choice illum_test_support
                      nlohmann_json::nlohmann_json illum_warnings)
# One CTest entry per test, named gl.<Suite>.<Test>, so that -R selects what it names and a
# failure is reported by its name; each process makes its own context (tens of milliseconds).
gtest_discover_tests(gl_tests TEST_PREFIX "gl." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)

add_executable(cli_tests
  cli/bad_input_test.cpp
  cli/render_test.cpp
  cli/export_shaders_test.cpp
  cli/export_switches_test.cpp
  cli/export_package_test.cpp
  cli/reads_kept_test.cpp
  cli/scenes_test.cpp
  cli/viewer_test.cpp
  cli/viewer_lesson_test.cpp
  cli/viewer_safety_test.cpp
  cli/faults_test.cpp
  cli/compare_test.cpp
  cli/hostile_environment_test.cpp
  cli/batch_test.cpp
  cli/data_safety_test.cpp
  cli/goldens_state_test.cpp
  cli/video_safety_test.cpp
  cli/reports_test.cpp
  cli/gpu_limits_test.cpp)
target_link_libraries(cli_tests PRIVATE illum_test_support GTest::gtest_main illum_warnings)
target_compile_definitions(cli_tests PRIVATE ILLUM_XMLLINT="${ILLUM_XMLLINT}")
add_dependencies(cli_tests illum)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)

add_executable(peer_tests peer/fixed_function_test.cpp)
target_link_libraries(peer_tests PRIVATE illum_reference illum_test_support illum_warnings)
add_test(NAME peer_tests COMMAND peer_tests)

# The cost model on the machine at hand, alone like the bench: its measurements beside other
# tests would measure the other tests (one of them loads every core on purpose).
add_executable(cost_tests gl/cost_model_test.cpp support/gl_support.cpp)
target_link_libraries(cost_tests PRIVATE illum_reference illum_choice illum_test_support
                      GTest::gtest_main illum_warnings)
add_test(NAME cost_tests COMMAND cost_tests)
set_tests_properties(cost_tests PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)

# The benchmark's own check: one process runs `illum bench --quick` once for all its tests,
# alone, since frames timed beside other tests would measure the other tests.
# The --max-error cache's tests run here too: a cached cost model is checked with timed frames,
# which a neighbouring test would stretch.
add_executable(bench_tests cli/bench_test.cpp cli/cost_model_test.cpp)
target_link_libraries(bench_tests PRIVATE illum_test_support GTest::gtest_main illum_warnings)
add_dependencies(bench_tests illum)
add_test(NAME bench_tests COMMAND bench_tests)
set_tests_properties(bench_tests PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)

# The example hosts (examples/): each draws the same scene with illum's exported shaders and
# is compared with `illum render` of it, within the exact-frame budget on interior pixels.
# Phong, Blinn and Gouraud, 1 and 4 lights, in four hosts (three.js with both materials).
add_subdirectory(${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/examples)
add_executable(example_compare examples/example_compare.cpp)
target_link_libraries(example_compare PRIVATE illum_image ${ILLUM_STB_LIBRARY} illum_warnings)
add_executable(reference_frame examples/reference_frame.cpp)
target_link_libraries(reference_frame PRIVATE illum_reference illum_image illum_warnings)
set(ILLUM_EXAMPLE_ENVIRONMENT
  ILLUM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  ILLUM_EXECUTABLE=$<TARGET_FILE:illum>
  ILLUM_WRITE_SCENE=$<TARGET_FILE:write_scene>
  ILLUM_GL33_HOST=$<TARGET_FILE:gl33_host>
  ILLUM_VULKAN_HOST=$<TARGET_FILE:vulkan_host>
  ILLUM_EXAMPLE_COMPARE=$<TARGET_FILE:example_compare>
  ILLUM_REFERENCE_FRAME=$<TARGET_FILE:reference_frame>
  ILLUM_SPIRV_VAL=${ILLUM_SPIRV_VAL}
  ILLUM_NODE=${ILLUM_NODE}
  ILLUM_EXAMPLE_OUTPUT=${PROJECT_BINARY_DIR}/test-output/examples)
foreach(host gl33 vulkan webgl2 three three-shader three-linear three-composer babylon
        playcanvas npm three-lights three-lights-linear)
  set(programs phong blinn gouraud)
  if(host MATCHES "^three-lights")
    set(programs phong blinn)  # the bridge is a per-pixel fragment stage
  endif()
  foreach(program ${programs})
    foreach(lights 1 4)
      set(name example_${host}_${program}_${lights})
      add_test(NAME ${name}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_example.sh ${host} ${program}
                       ${lights})
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ILLUM_EXAMPLE_ENVIRONMENT}"
                           TIMEOUT 240 LABELS examples)
    endforeach()
  endforeach()
endforeach()
# The comparison can fail: a Blinn frame against the reference's Phong frame of the same scene
# is over the budget (the highlights differ), so this test passes only when example_compare
# says so.
add_test(NAME example_compare_rejects_another_program
         COMMAND bash -c "set -e; w=$ILLUM_EXAMPLE_OUTPUT/reject; rm -rf $w; mkdir -p $w; \
$ILLUM_WRITE_SCENE $w/scene.gltf 1; \
$ILLUM_REFERENCE_FRAME $w/scene.gltf phong 320x240 $w/reference.png; \
$ILLUM_EXECUTABLE export-shaders --lights 1 --out $w/shaders >/dev/null; \
$ILLUM_GL33_HOST $w/shaders blinn 1 $w/blinn.png; \
rc=0; $ILLUM_EXAMPLE_COMPARE $w/reference.png $w/blinn.png 'blinn against phong' || rc=\$?; \
test \$rc -eq 1")
set_tests_properties(example_compare_rejects_another_program PROPERTIES
                     ENVIRONMENT "${ILLUM_EXAMPLE_ENVIRONMENT}" LABELS examples)

# glTF's lights and base colour against three.js's own implementation of them (docs/model.md,
# section 7): the same files, diffuse only, in illum and in three (MeshLambertMaterial); the
# textured one has a mipmapped base colour texture on the floor and COLOR_0 on the ball. Each threshold
# is about three times what is measured here, and far below what a light that ignored its
# falloff, range or cone would give. The point and the sun match but for a few edge pixels;
# three squares the range window (mean 3.6 levels against 11 with the range ignored) and
# blends the spot's cones with smoothstep (3% of the pixels, the penumbra ring, against 49%).
foreach(case "point:--mean:0.5:--bad-share:0.002" "directional:--mean:0.5:--bad-share:0.002"
             "point-range:--mean:5:--p99:20" "spot:--mean:1.5:--bad-share:0.06"
             "textured:--mean:0.5:--bad-share:0.002"
             "BoxTextured-lit:--mean:0.5:--bad-share:0.005"
             "BoxVertexColors-lit:--mean:0.5:--bad-share:0.002")
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 scene)
  list(SUBLIST case 1 -1 thresholds)
  add_test(NAME three_gltf_${scene}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/compare_three.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/three/${scene}.gltf ${thresholds})
  set_tests_properties(three_gltf_${scene} PROPERTIES ENVIRONMENT "${ILLUM_EXAMPLE_ENVIRONMENT}"
                       TIMEOUT 240 LABELS examples)
endforeach()

# docs/ci.md's advice for goldens checked on another renderer holds on the lecture scenes
# (camera jitter and Mesa's softpipe within it, a 10% exponent change outside it).
add_test(NAME cross_renderer_advice
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/cross-renderer ${PROJECT_SOURCE_DIR}/assets
                 ${PROJECT_BINARY_DIR}/test-output/cross-renderer.csv)
set_tests_properties(cross_renderer_advice PROPERTIES
                     ENVIRONMENT "ILLUM=$<TARGET_FILE:illum>;ILLUM_CHECK_ADVICE=1;PATH=$ENV{PATH}")

# docs/ci.md's GitHub Actions workflow parses, passes GitHub's workflow schema, and its goldens
# command and render step work as written on the lecture scenes.
add_test(NAME readme_workflow
         COMMAND ${ILLUM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validator/workflow.mjs
                 ${PROJECT_SOURCE_DIR}/docs/ci.md $<TARGET_FILE:illum> ${PROJECT_SOURCE_DIR}/assets
                 ${PROJECT_BINARY_DIR}/test-output/workflow)

# `cmake --install` gives a working illum: it renders from the installed path, with nothing of
# the build tree beside it.
add_test(NAME cmake_install
         COMMAND bash -c "set -e; p=${PROJECT_BINARY_DIR}/test-output/install; rm -rf $p; \
${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix $p >/dev/null; \
test -f $p/share/doc/illum/LICENSE; \
$p/bin/illum --version | grep -q '^illum ${PROJECT_VERSION}$'; \
cd $p && ./bin/illum render --size 32x18 --model phong --out frames 2>/dev/null; \
test -s frames/phong-0000.png")
