// SPDX-License-Identifier: MIT
#include "render/export_shaders.h"

#include "core/atomic_file.h"

namespace illum {
Status exportShaders(const ExportJob& job, const std::vector<ShaderFile>& files) {
  std::error_code ec;
  std::filesystem::create_directories(job.out, ec);
  if (ec || !std::filesystem::is_directory(job.out))
    return Error{ErrorKind::OutputFailed, job.out.string(), "cannot create the output folder"};
  for (ShadingModel model : kAllShadingModels) {
    auto source = assembleProgram(files, {model, job.lightCount, false}, job.target, false);
    if (!source) return source.error();
    const std::string name(nameOf(model));
    if (Status s = writeFileAtomically(job.out / (name + ".vert"), source->vertex); !s) return s;
    if (Status s = writeFileAtomically(job.out / (name + ".frag"), source->fragment); !s) return s;
  }
  return success();
}

}  // namespace illum
