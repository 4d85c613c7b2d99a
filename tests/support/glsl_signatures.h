// SPDX-License-Identifier: MIT
//
// A small, linear reader of the top-level declarations of shaders/lighting.glsl and of
// src/lighting/lighting.h, so that tests can hold the GLSL and C++ twins to each other by
// name, parameter and constant, without GL.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace illum::test {

struct Parameter {
  std::string
      type;  // "out float", "vec3", "IllumPointLight[]" / "const MaterialConstants&", "dvec3"
  std::string name;
};

struct Signature {
  std::string returnType;
  std::string name;
  std::vector<Parameter> parameters;
};

// The functions declared or defined at brace depth `depth` (0 for GLSL, 1 inside the C++
// header's namespace), in source order. Comments are skipped; one pass over the text.
std::vector<Signature> readSignatures(const std::string& source, int depth);

// The GLSL's top-level `const <type> NAME = <literal>;` declarations: name -> literal.
std::map<std::string, std::string> readGlslConstants(const std::string& source);

// The C++ twin's name of a GLSL library function: the GLSL's global prefix dropped,
// "illumPhongLobe" -> "phongLobe". The C++ side is in namespace illum::lighting instead.
std::string cppNameOf(const std::string& glslName);

// What differs between the GLSL library and its C++ twin: one line per difference, empty when
// they agree. cppConstants holds the C++ value of each GLSL constant, by GLSL name.
std::vector<std::string> twinDifferences(const std::string& glsl, const std::string& cppHeader,
                                         const std::map<std::string, double>& cppConstants);

}  // namespace illum::test
