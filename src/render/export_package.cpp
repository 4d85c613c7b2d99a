// SPDX-License-Identifier: MIT
#include "render/export_package.h"

#include "core/json_text.h"
#include "core/version.h"
#include "lighting/shading_model.h"

namespace illum {
namespace {

constexpr GlslTarget kPackageTargets[] = {GlslTarget::Glsl330, GlslTarget::Es300, GlslTarget::Three,
                                          GlslTarget::PlayCanvas, GlslTarget::Vulkan};

// gouraud-blinn: gouraudBlinn, the program's name as a JavaScript identifier.
std::string identifier(std::string_view name) {
  std::string out;
  bool upper = false;
  for (const char c : name) {
    if (c == '-') {
      upper = true;
      continue;
    }
    out += upper ? char(c - 'a' + 'A') : c;
    upper = false;
  }
  return out;
}

Expected<std::string> targetModule(const std::vector<ShaderFile>& files, GlslTarget target,
                                   int lightCount) {
  const ExportJob job{target, ExportPart::Programs, {}, lightCount};
  std::string out = "// illum's programs for one target, made by illum " +
                    std::string(illumVersion()) + " (illum export-shaders --target npm --lights " +
                    std::to_string(lightCount) + "). Each text is the file that\n// " +
                    "export-shaders --target " + std::string(targetName(target)) +
                    " writes, as it is.\n";
  std::string table = "export const programs = {\n";
  for (ShadingModel model : kAllShadingModels) {
    const std::string name(nameOf(model));
    std::string stages;
    for (bool fragment : {false, true}) {
      auto text = exportedSource(files, job, model, fragment);
      if (!text) return text.error();
      // A JSON string is a JavaScript string literal too.
      stages += std::string(fragment ? ", fragment: " : "vertex: ") + jsonQuoted(*text);
    }
    out += "export const " + identifier(name) + " = { " + stages + " };\n";
    table += "  '" + name + "': " + identifier(name) + ",\n";
  }
  auto library = exportedSource(files, {target, ExportPart::Library, {}, lightCount},
                                ShadingModel::Phong, false);
  if (!library) return library.error();
  return out + table + "};\nexport const library = " + jsonQuoted(*library) + ";\n";
}

std::string typings() {
  std::string names;
  std::string members;
  for (ShadingModel model : kAllShadingModels) {
    const std::string name(nameOf(model));
    names += std::string(names.empty() ? "" : " | ") + "'" + name + "'";
    members += "  readonly " + identifier(name) + ": IllumProgram;\n";
  }
  std::string out =
      "// illum's exported GLSL: each program's two stages as text, per target.\n"
      "export interface IllumProgram {\n  readonly vertex: string;\n  readonly fragment: "
      "string;\n}\nexport type IllumProgramName = " +
      names + ";\nexport interface IllumTarget {\n" + members +
      "  readonly programs: Readonly<Record<IllumProgramName, IllumProgram>>;\n"
      "  /** The lighting functions alone, for a shader of your own. */\n"
      "  readonly library: string;\n}\n";
  for (GlslTarget target : kPackageTargets)
    out += "export declare const " + std::string(targetName(target)) + ": IllumTarget;\n";
  return out;
}

std::string packageJson(int lightCount) {
  std::string files = "\"index.js\", \"index.d.ts\"";
  for (GlslTarget target : kPackageTargets)
    files += ", \"" + std::string(targetName(target)) + ".js\"";
  return "{\n  \"name\": \"illum-shaders\",\n  \"version\": \"" + std::string(illumVersion()) +
         "\",\n  \"description\": \"illum's Phong, Blinn-Phong and Gouraud GLSL programs, " +
         std::to_string(lightCount) +
         " lights, as text for WebGL2, three.js, PlayCanvas, desktop GL and Vulkan\",\n"
         "  \"license\": \"MIT\",\n  \"type\": \"module\",\n  \"main\": \"index.js\",\n"
         "  \"types\": \"index.d.ts\",\n  \"exports\": {\n    \".\": {\n"
         "      \"types\": \"./index.d.ts\",\n      \"default\": \"./index.js\"\n    }\n  },\n"
         "  \"sideEffects\": false,\n  \"files\": [" +
         files + "]\n}\n";
}

}  // namespace

Expected<std::vector<NamedFile>> npmPackageFiles(const std::vector<ShaderFile>& files,
                                                 int lightCount) {
  std::vector<NamedFile> out;
  std::string index = "// illum's exported GLSL, one module per target (illum " +
                      std::string(illumVersion()) + ").\n";
  for (GlslTarget target : kPackageTargets) {
    const std::string name(targetName(target));
    auto module = targetModule(files, target, lightCount);
    if (!module) return module.error();
    out.push_back({name + ".js", std::move(module.value())});
    index += "export * as " + name + " from './" + name + ".js';\n";
  }
  out.push_back({"index.js", index});
  out.push_back({"index.d.ts", typings()});
  out.push_back({"package.json", packageJson(lightCount)});
  return out;
}

}  // namespace illum
