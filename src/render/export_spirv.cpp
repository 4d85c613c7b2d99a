// SPDX-License-Identifier: MIT
#include "render/export_spirv.h"

#ifdef ILLUM_HAVE_GLSLANG
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>
#endif

namespace illum {

#ifdef ILLUM_HAVE_GLSLANG

bool haveSpirvCompiler() {
  return true;
}

Expected<std::vector<std::uint32_t>> compileToSpirv(const std::string& source, ShaderStage stage,
                                                    const std::string& name) {
  // glslang's process-wide tables; never finalized, since a later export may need them again.
  static std::once_flag initialized;
  std::call_once(initialized, [] { glslang::InitializeProcess(); });

  const EShLanguage language = stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(language);
  const char* text = source.c_str();
  const char* names[] = {name.c_str()};
  shader.setStringsWithLengthsAndNames(&text, nullptr, names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
  const auto failure = [&name](const std::string& what, const char* log) {
    std::string first(log);
    if (first.size() > 400) first = first.substr(0, 400) + "...";
    while (!first.empty() && (first.back() == '\n' || first.back() == ' ')) first.pop_back();
    return Error{ErrorKind::ShaderCompile, name, what + ": " + first};
  };
  if (!shader.parse(GetDefaultResources(), 450, false, messages))
    return failure("glslang could not compile it", shader.getInfoLog());
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) return failure("glslang could not link it", program.getInfoLog());
  std::vector<std::uint32_t> spirv;
  glslang::SpvOptions options;
  options.validate = true;  // glslang's own checks; the tests also run spirv-val
  glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &options);
  if (spirv.empty()) return Error{ErrorKind::ShaderCompile, name, "glslang wrote no SPIR-V"};
  return spirv;
}

#else

bool haveSpirvCompiler() {
  return false;
}

Expected<std::vector<std::uint32_t>> compileToSpirv(const std::string&, ShaderStage,
                                                    const std::string& name) {
  return Error{ErrorKind::OutputFailed, name,
               "this illum was built without glslang (Debian's glslang-dev): no SPIR-V"};
}

#endif

}  // namespace illum
