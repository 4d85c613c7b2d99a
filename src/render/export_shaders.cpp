// SPDX-License-Identifier: MIT
#include "render/export_shaders.h"

#include "core/atomic_file.h"
#include "core/version.h"
#include "render/export_package.h"
#include "render/export_spirv.h"
#include "render/shader_interface.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace illum {
namespace {

const ShaderFile* find(const std::vector<ShaderFile>& files, const std::string& name) {
  for (const ShaderFile& file : files)
    if (file.name == name) return &file;
  return nullptr;
}

std::string_view hostName(GlslTarget target) {
  switch (target) {
    case GlslTarget::Glsl330:
      return "desktop OpenGL 3.3 core (GLSL 330)";
    case GlslTarget::Es300:
      return "WebGL2 / OpenGL ES 3.0 (GLSL ES 300)";
    case GlslTarget::Three:
      return "three.js: ShaderMaterial or RawShaderMaterial with glslVersion: THREE.GLSL3";
    case GlslTarget::Vulkan:
      return "Vulkan (GLSL 450, and the .spv beside it is this file compiled)";
    case GlslTarget::PlayCanvas:
      return "PlayCanvas: ShaderMaterial's vertexGLSL and fragmentGLSL, on WebGL2";
  }
  return "";
}

std::string_view readmeSection(GlslTarget target) {
  switch (target) {
    case GlslTarget::Glsl330:
      return "#desktop-opengl-33";
    case GlslTarget::Es300:
      return "#webgl2";
    case GlslTarget::Three:
      return "#threejs";
    case GlslTarget::Vulkan:
      return "#vulkan";
    case GlslTarget::PlayCanvas:
      return "#playcanvas";
  }
  return "";
}

// What a host must set for one stage of a program, in the target's names: one item a line.
std::vector<std::string> inputsToSet(GlslTarget target, Evaluation evaluation, bool fragment,
                                     int lights) {
  const std::string range = "[0.." + std::to_string(lights - 1) + "]";
  const std::string lighting = "illumMaterial, illumAmbientIntensity, illumLights" + range +
                               " (positions in view space), and with ILLUM_SHAPED_LIGHTS 1 " +
                               "illumLightShapes" + range + " (glTF's lights)";
  const bool lightsHere = (evaluation == Evaluation::PerVertex) != fragment;
  if (target == GlslTarget::Vulkan) {
    // Gouraud's fragment stage reads only the vertex stage's outputs: no block there.
    if (fragment && !lightsHere) return {"nothing (it reads the vertex stage's outputs)"};
    std::vector<std::string> items = {
        "the uniform block IllumUniforms (set ILLUM_UNIFORM_SET 0, binding ILLUM_UNIFORM_BINDING "
        "0, "
        "byte offsets below)"};
    if (!fragment)
      items.push_back(
          "vertex attributes illumPosition at ILLUM_POSITION_LOCATION 0, illumNormal at "
          "ILLUM_NORMAL_LOCATION 1 (vec3, local space)");
    return items;
  }
  // glTF's base colour inputs, switched off unless the host defines ILLUM_BASE_COLOR_INPUTS 1.
  const std::string baseColor =
      fragment ? "with ILLUM_BASE_COLOR_INPUTS 1 illumBaseColorMap (an sRGB texture)"
               : "with ILLUM_BASE_COLOR_INPUTS 1 attributes illumColor (COLOR_0, vec4) at "
                 "ILLUM_COLOR_LOCATION 2, illumTexCoord (vec2) at ILLUM_TEX_COORD_LOCATION 3";
  const bool hasBaseColor = target == GlslTarget::Glsl330 || target == GlslTarget::Es300;
  if (fragment) {
    if (!hasBaseColor)
      return {lightsHere ? lighting : "nothing (it reads the vertex stage's outputs)"};
    return {lightsHere ? lighting
                       : "nothing but the texture below (it reads the vertex stage's outputs)",
            baseColor};
  }
  std::vector<std::string> items;
  if (target == GlslTarget::Three) {
    items.push_back(
        "three.js sets position, normal, modelViewMatrix, projectionMatrix, "
        "normalMatrix");
  } else {
    items.push_back("illumClipFromLocal, illumViewFromLocal, illumNormalViewFromLocal");
    items.push_back(target == GlslTarget::PlayCanvas
                        ? "attributes illumPosition as SEMANTIC_POSITION, illumNormal as "
                          "SEMANTIC_NORMAL (vec3, local space)"
                        : "attributes illumPosition at ILLUM_POSITION_LOCATION 0, illumNormal at "
                          "ILLUM_NORMAL_LOCATION 1 (vec3, local space)");
  }
  if (lightsHere) items.push_back(lighting);
  if (hasBaseColor) items.push_back(baseColor);
  return items;
}

// The defines a file reads from its host: every ILLUM_ name it guards with #ifndef or tests with
// defined() or #ifdef.
std::vector<std::string> guardedSwitches(const std::string& source) {
  std::vector<std::string> names;
  const auto add = [&](std::size_t at) {
    std::size_t end = at;
    while (end < source.size() &&
           (std::isalnum(static_cast<unsigned char>(source[end])) || source[end] == '_'))
      ++end;
    const std::string name = source.substr(at, end - at);
    if (name.rfind("ILLUM_", 0) == 0 && std::find(names.begin(), names.end(), name) == names.end())
      names.push_back(name);
  };
  for (const std::string marker : {"#ifndef ", "defined(", "#ifdef "})
    for (std::size_t at = source.find(marker); at != std::string::npos;
         at = source.find(marker, at + 1))
      add(at + marker.size());
  return names;
}

std::string banner(const ExportJob& job, const std::string& what,
                   const std::vector<std::string>& set, const std::vector<std::string>& switches,
                   bool fragment) {
  std::ostringstream out;
  out << "// " << what << "\n"
      << "// For "
      << (job.part == ExportPart::Library
              ? "any GLSL 330, ES 300 or 450 shader, three.js chunks included"
              : hostName(job.target))
      << ".\n// Made by illum " << illumVersion() << " (illum export-shaders --target "
      << targetName(job.target) << (job.part == ExportPart::Library ? " --part library" : "")
      << " --lights " << job.lightCount << ").\n"
      << "// Plain text to embed as it is, even in a JavaScript template literal: no backtick and "
         "no dollar-brace.\n";
  for (std::size_t i = 0; i < set.size(); ++i)
    out << (i ? "//      " : "// Set: ") << set[i] << "\n";
  if (job.part == ExportPart::Library)
    out << "// Results: linear RGB, unclamped. illumLinearToSrgb() encodes for an sRGB target.\n";
  else if (fragment && job.target == GlslTarget::Three)
    out << "// Output: in a ShaderMaterial, three's linearToOutputTexel() (it follows\n"
           "// outputColorSpace, render targets and EffectComposer) as long as ILLUM_OUTPUT_SRGB\n"
           "// is not defined. In a RawShaderMaterial, sRGB (ILLUM_OUTPUT_SRGB 1: define it 0\n"
           "// for a linear target).\n";
  else if (fragment && job.target == GlslTarget::PlayCanvas)
    out << "// Output: linear RGB into PlayCanvas's pcFragColor0, which reaches a canvas as it "
           "is:\n"
           "// material.setDefine('ILLUM_OUTPUT_SRGB', true) encodes it for one.\n";
  else if (fragment)
    out << "// Output: linear RGB (ILLUM_OUTPUT_SRGB 0), clamped by the framebuffer.\n";
  if (job.target == GlslTarget::PlayCanvas)
    out << "// Switches are on when defined and off when not (PlayCanvas reads #if X as defined "
           "X):\n"
           "// material.setDefine(name, true) or (name, false).\n";
  out << "// Defines, each overridable by defining it first ("
      << (job.target == GlslTarget::Three || job.target == GlslTarget::PlayCanvas ||
                  job.part == ExportPart::Library
              ? "a #define before this file"
              : "after the #version line")
      << ", or an\n// engine's defines):";
  std::size_t column = 21;  // after "// engine's defines):"
  for (std::size_t i = 0; i < switches.size(); ++i) {
    const std::string item = " " + switches[i] + (i + 1 < switches.size() ? "," : ".");
    if (column + item.size() > 96) {
      out << "\n//  ";
      column = 4;
    }
    out << item;
    column += item.size();
  }
  if (job.part == ExportPart::Programs && job.target != GlslTarget::Glsl330 &&
      job.target != GlslTarget::Es300)
    out << "\n// Not in this target: ILLUM_SHAPED_LIGHTS and ILLUM_BASE_COLOR_INPUTS (an #error if "
           "on).";
  out << "\n// illum's docs/model.md (section 5) says what each means.\n"
      << "// Read illum's docs/shaders.md, \"The shaders in your app\" ("
      << (job.part == ExportPart::Library ? "#the-shaders-in-your-app" : readmeSection(job.target))
      << ").\n";
  return out.str();
}

// The version line (and precision) must stay first where there is one.
std::string withBanner(const std::string& source, const std::string& text) {
  if (source.rfind("#version", 0) != 0) return text + source;
  const std::size_t line = source.find('\n') + 1;
  return source.substr(0, line) + text + source.substr(line);
}

}  // namespace

std::string_view targetName(GlslTarget target) {
  switch (target) {
    case GlslTarget::Glsl330:
      return "glsl330";
    case GlslTarget::Es300:
      return "es300";
    case GlslTarget::Three:
      return "three";
    case GlslTarget::Vulkan:
      return "vulkan";
    case GlslTarget::PlayCanvas:
      return "playcanvas";
  }
  return "";
}

Expected<std::string> exportedSource(const std::vector<ShaderFile>& files, const ExportJob& job,
                                     ShadingModel model, bool fragment) {
  if (job.part == ExportPart::Library) {
    const ShaderFile* library = find(files, "lighting.glsl");
    const ShaderFile* encoding = find(files, "encoding.glsl");
    if (!library) return Error{ErrorKind::FileNotFound, "lighting.glsl", "shader file missing"};
    if (!encoding) return Error{ErrorKind::FileNotFound, "encoding.glsl", "shader file missing"};
    const std::string body = "#ifndef ILLUM_LIGHT_COUNT\n#define ILLUM_LIGHT_COUNT " +
                             std::to_string(job.lightCount) +
                             "  // define your own before this file to change it\n#endif\n\n" +
                             library->text + "\n" + encoding->text;
    return banner(job,
                  "illum's lighting library: the Phong and Blinn-Phong model as functions, for "
                  "your own main().",
                  {"nothing: it declares no uniforms, inputs or outputs",
                   "call illumIlluminate() with your values"},
                  guardedSwitches(body), false) +
           body;
  }
  auto source = assembleProgram(files, {model, job.lightCount, false}, job.target, false);
  if (!source) return source.error();
  const ProgramInfo& info = programInfo(model);
  const std::string what = "illum's " + std::string(info.name) + " program (" +
                           std::string(info.label) + "), " + (fragment ? "fragment" : "vertex") +
                           " stage.";
  const auto set = inputsToSet(job.target, info.evaluation, fragment, job.lightCount);
  const std::string& text = fragment ? source->fragment : source->vertex;
  return withBanner(text, banner(job, what, set, guardedSwitches(text), fragment));
}

Status exportShaders(const ExportJob& job, const std::vector<ShaderFile>& files) {
  // Every file is made before any is written, so a failed compile or an occupied name leaves
  // the folder as it was.
  std::vector<NamedFile> exported;
  if (job.npmPackage) {
    auto package = npmPackageFiles(files, job.lightCount);
    if (!package) return package.error();
    return writeFileSet(job.out, *package, "--out");
  }
  if (job.part == ExportPart::Library) {
    auto text = exportedSource(files, job, ShadingModel::Phong, false);
    if (!text) return text.error();
    exported.push_back({kExportedLibraryFile, std::move(text.value())});
    return writeFileSet(job.out, exported, "--out");
  }
  for (ShadingModel model : kAllShadingModels) {
    for (bool fragment : {false, true}) {
      auto text = exportedSource(files, job, model, fragment);
      if (!text) return text.error();
      const std::string name = std::string(nameOf(model)) + (fragment ? ".frag" : ".vert");
      exported.push_back({name, *text});
      if (job.target != GlslTarget::Vulkan) continue;
      auto spirv =
          compileToSpirv(*text, fragment ? ShaderStage::Fragment : ShaderStage::Vertex, name);
      if (!spirv) return spirv.error();
      exported.push_back({name + ".spv", std::string(reinterpret_cast<const char*>(spirv->data()),
                                                     spirv->size() * sizeof(std::uint32_t))});
    }
  }
  // A Vulkan host fills the uniform block: its layout as a C struct, from the same description.
  if (job.target == GlslTarget::Vulkan)
    exported.push_back({kUniformBlockHeader, uniformBlockHeader()});
  return writeFileSet(job.out, exported, "--out");
}

}  // namespace illum
