// SPDX-License-Identifier: MIT
// tinygltf's implementation compiled here, so the fuzzer sees (and instruments) the parser
// too; the normal build links Debian's libtinygltf instead. Images are never decoded by
// illum, so stb is left out (TINYGLTF_NO_STB_IMAGE*, set for the whole target by CMake).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
