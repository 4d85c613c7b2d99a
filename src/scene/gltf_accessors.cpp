// SPDX-License-Identifier: MIT
#include "scene/gltf_accessors.h"

#include "scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>

namespace illum {
namespace {

std::size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

bool isUnsignedInteger(int componentType) {
  return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// One component as a float, with glTF's rules for normalized integers.
float componentAsFloat(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(*p);
      return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float(v / 4294967295.0) : float(v);
    }
  }
  return 0.0f;
}

// An unsigned integer component, exactly; only called for unsigned component types.
std::uint32_t componentAsIndex(const unsigned char* p, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::string element(const char* array, int index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

Status AccessorReader::count(int index, std::size_t& out) const {
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return Error{ErrorKind::BadScene, "", element("accessors", index) + ": does not exist"};
  out = model_.accessors[index].count;
  return success();
}

Status AccessorReader::checkedView(int accessorIndex, std::size_t count, std::size_t elementSize,
                                   int viewIndex, std::size_t byteOffset,
                                   const unsigned char*& data, std::size_t& stride) const {
  const std::string where = element("accessors", accessorIndex);
  if (viewIndex < 0 || std::size_t(viewIndex) >= model_.bufferViews.size())
    return Error{ErrorKind::BadScene, "",
                 where + ": bufferView " + std::to_string(viewIndex) + " does not exist"};
  const tinygltf::BufferView& view = model_.bufferViews[viewIndex];
  const std::string viewName = element("bufferViews", viewIndex);
  if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
    return Error{ErrorKind::BadScene, "",
                 viewName + ": buffer " + std::to_string(view.buffer) + " does not exist"};
  const std::vector<unsigned char>& buffer = model_.buffers[view.buffer].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    return Error{ErrorKind::BadScene, "",
                 viewName + ": range exceeds " + element("buffers", view.buffer) + " (" +
                     std::to_string(buffer.size()) + " bytes)"};
  stride = view.byteStride != 0 ? view.byteStride : elementSize;
  if (stride < elementSize)
    return Error{ErrorKind::BadScene, "", viewName + ": byteStride is smaller than one element"};
  if (count == 0) {
    data = buffer.data() + view.byteOffset;
    return success();
  }
  // The last element must end inside the view; written to avoid overflow on huge counts.
  const std::size_t length = view.byteLength;
  if (byteOffset > length || elementSize > length - byteOffset ||
      (count - 1) > (length - byteOffset - elementSize) / stride)
    return Error{ErrorKind::BadScene, "",
                 where + ": " + std::to_string(count) + " elements exceed " + viewName};
  data = buffer.data() + view.byteOffset + byteOffset;
  return success();
}

// The one walk over dense and sparse data: convert(pointer to a component) gives a T.
template <typename T, typename Convert>
Status AccessorReader::read(int index, int components, std::size_t componentBytes,
                            std::vector<T>& out, Convert convert) const {
  const std::string where = element("accessors", index);
  const tinygltf::Accessor& accessor = model_.accessors[index];
  const std::size_t elementSize = componentBytes * components;
  // The view is checked before anything is allocated for it.
  const unsigned char* data = nullptr;
  std::size_t stride = 0;
  if (accessor.bufferView >= 0)
    if (Status status = checkedView(index, accessor.count, elementSize, accessor.bufferView,
                                    accessor.byteOffset, data, stride);
        !status)
      return status;
  out.assign(accessor.count * components, T{});
  if (data != nullptr) {
    for (std::size_t i = 0; i < accessor.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] = convert(data + i * stride + c * componentBytes);
  }
  if (!accessor.sparse.isSparse) return success();
  const auto& sparse = accessor.sparse;
  if (sparse.count < 1 || std::size_t(sparse.count) > accessor.count)
    return Error{ErrorKind::BadScene, "",
                 where + ": sparse.count " + std::to_string(sparse.count) +
                     " must be from 1 to count (" + std::to_string(accessor.count) + ")"};
  const auto count = std::size_t(sparse.count);
  const int indexType = sparse.indices.componentType;
  if (!isUnsignedInteger(indexType))
    return Error{ErrorKind::BadScene, "",
                 where +
                     ": sparse.indices.componentType must be an "
                     "unsigned integer type"};
  const std::size_t indexSize = componentSize(indexType);
  const unsigned char* indexData = nullptr;
  const unsigned char* valueData = nullptr;
  std::size_t indexStride = 0, valueStride = 0;
  if (Status status = checkedView(index, count, indexSize, sparse.indices.bufferView,
                                  sparse.indices.byteOffset, indexData, indexStride);
      !status)
    return status;
  if (Status status = checkedView(index, count, elementSize, sparse.values.bufferView,
                                  sparse.values.byteOffset, valueData, valueStride);
      !status)
    return status;
  // Sparse index and value arrays are tightly packed whatever their views' byteStride.
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t target = componentAsIndex(indexData + i * indexSize, indexType);
    if (target >= accessor.count)
      return Error{ErrorKind::BadScene, "",
                   where + ": sparse.indices[" + std::to_string(i) + "] is " +
                       std::to_string(target) + ", past the last element (" +
                       std::to_string(accessor.count - 1) + ")"};
    for (int c = 0; c < components; ++c)
      out[std::size_t(target) * components + c] =
          convert(valueData + i * elementSize + c * componentBytes);
  }
  return success();
}

Status AccessorReader::readFloats(int index, int components, std::vector<float>& out) const {
  const std::string where = element("accessors", index);
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return Error{ErrorKind::BadScene, "", where + ": does not exist"};
  const tinygltf::Accessor& accessor = model_.accessors[index];
  if (tinygltf::GetNumComponentsInType(accessor.type) != components)
    return Error{ErrorKind::BadScene, "",
                 where + ": expected " + std::to_string(components) + " components per element"};
  const std::size_t size = componentSize(accessor.componentType);
  if (size == 0) return Error{ErrorKind::BadScene, "", where + ": unknown componentType"};
  if (accessor.count > kMaxSceneVertices)
    return Error{ErrorKind::BadScene, "",
                 where + ": " + std::to_string(accessor.count) +
                     " elements exceed illum's limit of " + std::to_string(kMaxSceneVertices)};
  const int type = accessor.componentType;
  const bool normalized = accessor.normalized;
  return read(index, components, size, out, [type, normalized](const unsigned char* p) {
    return componentAsFloat(p, type, normalized);
  });
}

Status AccessorReader::readIndices(int index, std::size_t vertexCount,
                                   std::vector<std::uint32_t>& out) const {
  const std::string where = element("accessors", index);
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return Error{ErrorKind::BadScene, "", where + ": does not exist"};
  const tinygltf::Accessor& accessor = model_.accessors[index];
  if (accessor.type != TINYGLTF_TYPE_SCALAR || !isUnsignedInteger(accessor.componentType))
    return Error{ErrorKind::BadScene, "", where + ": indices must be unsigned integer scalars"};
  if (accessor.count > kMaxSceneIndices)
    return Error{ErrorKind::BadScene, "",
                 where + ": " + std::to_string(accessor.count) +
                     " indices exceed illum's limit of " + std::to_string(kMaxSceneIndices)};
  if (accessor.bufferView < 0 && !accessor.sparse.isSparse)
    return Error{ErrorKind::BadScene, "", where + ": indices need a bufferView"};
  const int type = accessor.componentType;
  if (Status status = read(index, 1, componentSize(type), out,
                           [type](const unsigned char* p) { return componentAsIndex(p, type); });
      !status)
    return status;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] >= vertexCount)
      return Error{ErrorKind::BadScene, "",
                   where + ": index " + std::to_string(out[i]) + " at " + std::to_string(i) +
                       " exceeds the vertex count " + std::to_string(vertexCount)};
  return success();
}

}  // namespace illum
