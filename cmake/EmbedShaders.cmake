# SPDX-License-Identifier: MIT
# Run as a script: writes OUTPUT, a C++ file that holds every shader in SHADER_DIR as a raw
# string, so the binary needs no shader files at run time.
file(GLOB SHADERS "${SHADER_DIR}/*.glsl" "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.frag")
list(SORT SHADERS)
set(body "")
foreach(shader IN LISTS SHADERS)
  file(READ "${shader}" text)
  get_filename_component(name "${shader}" NAME)
  string(APPEND body "    {\"${name}\", R\"illum_glsl(${text})illum_glsl\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from shaders/ by cmake/EmbedShaders.cmake. Do not edit.\n"
  "#include \"render/shader_library.h\"\n\n"
  "namespace illum {\n\n"
  "const std::vector<ShaderFile>& embeddedShaderFiles() {\n"
  "  static const std::vector<ShaderFile> files = {\n${body}  };\n"
  "  return files;\n"
  "}\n\n"
  "}  // namespace illum\n")
# Only touch the output when it changes, so an unrelated edit rebuilds nothing.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
