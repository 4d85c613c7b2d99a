# SPDX-License-Identifier: MIT
# Built only by the fuzz preset (clang, ILLUM_FUZZ=ON).
add_executable(scene_loader_fuzzer scene_loader_fuzzer.cpp)
target_link_libraries(scene_loader_fuzzer PRIVATE illum_scene)
target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer)
