// SPDX-License-Identifier: MIT
//
// glTF accessors read into plain arrays, with every offset, stride, count and index checked
// against the buffers first. Internal to the glTF reader (it knows tinygltf's Model).
#pragma once

#include "core/error.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace illum {

// Errors here name the element ("accessors[3]: count exceeds bufferViews[1]") and leave the
// subject empty: the caller knows the file.
std::string element(const char* array, int index);

class AccessorReader {
 public:
  explicit AccessorReader(const tinygltf::Model& model) : model_(model) {}

  // The elements' count of accessor index, or an Error when it does not exist.
  Status count(int index, std::size_t& out) const;

  // components floats per element, with glTF's rules for normalized integers; sparse
  // substitutions applied.
  Status readFloats(int index, int components, std::vector<float>& out) const;

  // Unsigned integer indices, exactly (sparse ones too), each below vertexCount.
  Status readIndices(int index, std::size_t vertexCount, std::vector<std::uint32_t>& out) const;

 private:
  template <typename T, typename Convert>
  Status read(int index, int components, std::size_t componentBytes, std::vector<T>& out,
              Convert convert) const;
  Status checkedView(int accessorIndex, std::size_t count, std::size_t elementSize, int viewIndex,
                     std::size_t byteOffset, const unsigned char*& data, std::size_t& stride) const;

  const tinygltf::Model& model_;
};

}  // namespace illum
