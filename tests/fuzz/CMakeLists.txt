# SPDX-License-Identifier: MIT
# Built only by the fuzz preset (clang, ILLUM_FUZZ=ON); run by scripts/fuzz.
# The scene loader, glTF text and GLB containers, with a structure-aware mutator.
add_executable(scene_loader_fuzzer scene_loader_fuzzer.cpp gltf_mutator.cpp)
target_link_libraries(scene_loader_fuzzer PRIVATE illum_scene)
target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer)

# The driver compile-log parser.
add_executable(compile_log_fuzzer compile_log_fuzzer.cpp)
target_link_libraries(compile_log_fuzzer PRIVATE illum_all)
target_link_options(compile_log_fuzzer PRIVATE -fsanitize=fuzzer)

# The viewer's --actions parser.
add_executable(actions_fuzzer actions_fuzzer.cpp)
target_link_libraries(actions_fuzzer PRIVATE illum_all)
target_link_options(actions_fuzzer PRIVATE -fsanitize=fuzzer)

# The goldens' manifest.
add_executable(manifest_fuzzer manifest_fuzzer.cpp)
target_link_libraries(manifest_fuzzer PRIVATE illum_render)
target_link_options(manifest_fuzzer PRIVATE -fsanitize=fuzzer)
