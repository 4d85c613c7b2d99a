// SPDX-License-Identifier: MIT
//
// The files side of the glTF reader: bytes checked (gltf_guard), parsed by tinygltf with file
// callbacks that stay inside the model's folder, then read into a Scene (gltf_reader).
#include "scene/gltf_loader.h"

#include "core/file_read.h"
#include "scene/gltf_guard.h"
#include "scene/gltf_reader.h"

#include <tiny_gltf.h>

#include <map>

namespace illum {
namespace {

// External files (buffers and images) are read only from inside the model's
// folder: tinygltf's defaults would expand "~" and environment variables and follow any path.
struct ExternalFiles {
  std::filesystem::path folder;  // canonical
  std::string baseDir;           // as given to tinygltf, which asks for baseDir + "/" + URI
  // tinygltf's decoding of each file URI ('+' as a space) to RFC 3986's ('+' as a plus).
  std::map<std::string, std::string> uriNames;
  std::uintmax_t bytesLeft = kMaxSceneFileBytes;
  std::vector<std::filesystem::path> read;
  // Why each refused file was refused: tinygltf only warns when an image's file cannot be read,
  // and the reader's error then says why.
  std::map<std::string, std::string> refusals;
};

// tinygltf asks for baseDir + "/" + its own decoding of the URI; this is the file RFC 3986
// means by that URI.
std::string fileMeant(const std::string& path, const ExternalFiles& files) {
  if (path.rfind(files.baseDir, 0) != 0) return path;
  std::string relative = path.substr(files.baseDir.size());
  if (!relative.empty() && relative[0] == '/') relative.erase(0, 1);
  const auto it = files.uriNames.find(relative);
  return it == files.uriNames.end() ? path
                                    : (std::filesystem::path(files.baseDir) / it->second).string();
}

bool externalFileExists(const std::string& path, void* userData) {
  // Say yes to anything that exists, so that readExternalFile gets to explain a refusal
  // instead of tinygltf reporting "file not found".
  std::error_code ec;
  return std::filesystem::exists(fileMeant(path, *static_cast<ExternalFiles*>(userData)), ec);
}

std::string keepPath(const std::string& path, void*) {
  return path;
}

bool readExternalFile(std::vector<unsigned char>* out, std::string* error, const std::string& path,
                      void* userData) {
  auto& files = *static_cast<ExternalFiles*>(userData);
  const std::string name = fileMeant(path, files);
  std::error_code ec;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(name, ec);
  const auto relative = resolved.lexically_relative(files.folder);
  if (ec || relative.empty() || *relative.begin() == "..") {
    *error = "'" + path + "' is outside the model's folder (absolute, '..' or a symbolic link)";
    files.refusals[name] = "it is outside the model's folder (absolute, '..' or a symbolic link)";
    return false;
  }
  auto bytes = readRegularFile(resolved, files.bytesLeft, ErrorKind::BadScene);
  if (!bytes) files.refusals[name] = bytes.error().message;
  if (!bytes) {
    *error = "'" + path + "' " +
             (bytes.error().kind == ErrorKind::BadScene
                  ? "would exceed illum's limit of " + describeByteCount(kMaxSceneFileBytes) +
                        " per scene"
                  : bytes.error().message);
    return false;
  }
  files.bytesLeft -= bytes->size();
  files.read.push_back(resolved);
  out->assign(bytes->begin(), bytes->end());
  return true;
}

bool refuseWrite(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
  *error = "illum never writes through the glTF reader";
  return false;
}

// tinygltf would decode every image with stb. Its bytes are kept instead, and the reader
// decodes only the base colour textures, within its budget, with libpng and libjpeg. An image in
// a bufferView is not touched here: tinygltf hands it over before checking the view's range,
// and the reader reads it itself.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace

Expected<Scene> loadGltfScene(const std::filesystem::path& path) {
  auto bytes = readRegularFile(path, kMaxSceneFileBytes, ErrorKind::BadScene);
  if (!bytes) return bytes.error();
  return parseGltfScene(*bytes, std::filesystem::absolute(path).parent_path(), path.string());
}

std::vector<std::filesystem::path> gltfExternalFiles(const std::filesystem::path& path) {
  auto bytes = readRegularFile(path, kMaxSceneFileBytes, ErrorKind::BadScene);
  std::vector<std::string> uris;
  if (!bytes || !checkGltfBytes(*bytes, path.string(), &uris)) return {};
  std::vector<std::filesystem::path> files;
  for (const std::string& uri : uris) {
    std::string fault;
    if (auto decoded = decodeFileUri(uri, fault))
      files.push_back(std::filesystem::absolute(path).parent_path() / *decoded);
  }
  return files;
}

Expected<Scene> parseGltfScene(const std::string& bytes, const std::filesystem::path& folder,
                               const std::string& name) {
  if (bytes.empty()) return Error{ErrorKind::BadJson, name, "file is empty"};
  if (bytes.size() > kMaxSceneFileBytes)
    return Error{
        ErrorKind::BadScene, name,
        "larger than illum's limit of " + std::to_string(kMaxSceneFileBytes >> 20) + " MiB"};
  std::vector<std::string> fileUris;
  if (Status checked = checkGltfBytes(bytes, name, &fileUris); !checked) return checked.error();
  const auto size = bytes.size();
  std::error_code ec;
  ExternalFiles externalFiles;
  externalFiles.folder = std::filesystem::weakly_canonical(folder, ec);
  externalFiles.baseDir = folder.string();
  for (const std::string& uri : fileUris) {
    std::string fault;
    const std::string decoded = decodeFileUri(uri, fault).value_or(uri);
    const auto [it, added] = externalFiles.uriNames.emplace(tinygltfDecodedUri(uri), decoded);
    if (!added && it->second != decoded)
      return Error{ErrorKind::BadScene, name,
                   "buffers: the URIs '" + uri +
                       "' and one that differs only in '+' or '%20' "
                       "name two files illum's glTF parser cannot tell apart"};
  }
  externalFiles.bytesLeft -= size;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keepImageBytes, nullptr);
  loader.SetFsCallbacks(
      {externalFileExists, keepPath, readExternalFile, refuseWrite, &externalFiles});
  tinygltf::Model model;
  std::string error, warning;
  const std::string baseDir = folder.string();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool isBinary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  bool loaded = false;
  try {
    loaded = isBinary ? loader.LoadBinaryFromMemory(&model, &error, &warning, data, unsigned(size),
                                                    baseDir)
                      : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                                   unsigned(size), baseDir);
  } catch (const std::bad_alloc&) {
    return Error{ErrorKind::OutOfMemory, name, "ran out of memory while parsing"};
  } catch (const std::exception& exception) {
    // tinygltf 2.7 throws on some malformed files (bad_alloc on a malformed percent-encoded
    // image URI, for one): a bad file, not a crash.
    return Error{ErrorKind::BadScene, name,
                 std::string("cannot be parsed (") + exception.what() + ")"};
  }
  if (!loaded) {
    const bool syntax =
        error.find("JSON") != std::string::npos || error.find("json") != std::string::npos;
    return Error{syntax ? ErrorKind::BadJson : ErrorKind::BadScene, name,
                 error.empty() ? "not a glTF 2.0 file" : firstLine(error)};
  }
  if (model.asset.version.rfind("2.", 0) != 0)
    return Error{ErrorKind::BadScene, name,
                 "asset.version is '" + model.asset.version + "', illum reads glTF 2.x"};
  // glTF 2.0, section 3.1: a loader refuses an asset whose minVersion it does not implement.
  if (const std::string& least = model.asset.minVersion; !least.empty() && least != "2.0")
    return Error{ErrorKind::BadScene, name,
                 "asset.minVersion is '" + least +
                     "': the file needs a reader of that glTF "
                     "version, and illum reads glTF 2.0"};

  Scene scene;
  if (Status read = readGltfModel(model, scene); !read) {
    std::string message = read.error().message;
    // "images[0]: no image data ('../x.png' was not read)": say why it was not.
    if (message.find("was not read)") != std::string::npos) {
      std::string why = "no such file";  // tinygltf asks only for files that exist
      for (const auto& [file, reason] : externalFiles.refusals)
        if (message.find(std::filesystem::path(file).filename().string()) != std::string::npos)
          why = reason;
      message += ": " + why;
    }
    return Error{read.error().kind, name, message};
  }
  scene.externalFiles = std::move(externalFiles.read);
  return scene;
}

}  // namespace illum
