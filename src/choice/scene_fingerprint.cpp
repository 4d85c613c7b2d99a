// SPDX-License-Identifier: MIT
//
// The loss cache's key: a hash of every value a frame of the scene depends on. A value left
// out here is an edit that reuses another scene's losses; tests/unit/scene_fingerprint_test.cpp
// edits each one in turn.
#include "choice/model_choice.h"

#include <cstring>

namespace illum::choice {
namespace {

// FNV-1a over 64-bit words (the tail bytewise): a scene's meshes are megabytes, hashed on
// every pick, cached or not.
class Fingerprint {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (std::uint64_t word = 0; i + 8 <= size; i += 8) {
      std::memcpy(&word, p + i, 8);
      hash_ = (hash_ ^ word) * kPrime;
    }
    for (; i < size; ++i) hash_ = (hash_ ^ p[i]) * kPrime;
  }
  template <typename T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  template <typename T>
  void value(const std::optional<T>& v) {
    value(v.has_value());
    if (v) value(*v);
  }
  template <typename T>
  void values(const std::vector<T>& v) {
    value(v.size());
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  // Word-wise FNV moves a word's high bits only upward; a final mix spreads them.
  std::uint64_t hash() const {
    std::uint64_t h = hash_;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    return h ^ (h >> 31);
  }

 private:
  static constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t hash_ = 14695981039346656037ull;
};

void add(Fingerprint& f, const Material& m) {
  const lighting::MaterialConstants& c = m.constants;
  f.value(c.baseColor), f.value(c.kAmbient), f.value(c.kDiffuse), f.value(c.kSpecular);
  f.value(c.shininess), f.value(c.normalized), f.value(m.doubleSided);
  f.value(c.form.exactBlinnFactor), f.value(c.form.specularTimesNoL);
  f.value(m.reference), f.value(m.baseColorTexture);
}

void add(Fingerprint& f, const Light& l) {
  f.value(l.positionWorld), f.value(l.color), f.value(l.intensity), f.value(l.type);
  f.value(l.directionWorld), f.value(l.range), f.value(l.innerConeAngle);
  f.value(l.outerConeAngle);
}

}  // namespace

std::uint64_t sceneFingerprint(const Scene& scene) {
  Fingerprint f;
  for (const Mesh& mesh : scene.meshes) {
    f.values(mesh.positions), f.values(mesh.normals), f.values(mesh.indices);
    f.values(mesh.colors), f.values(mesh.texCoords);
  }
  for (const Texture& t : scene.textures) {
    f.value(t.width), f.value(t.height), f.values(t.rgba);
    f.value(t.magFilter), f.value(t.minFilter), f.value(t.wrapS), f.value(t.wrapT);
  }
  f.value(scene.materials.size());
  for (const Material& m : scene.materials) add(f, m);
  f.value(scene.draws.size());
  for (const Draw& d : scene.draws) f.value(d.mesh), f.value(d.material), f.value(d.worldFromLocal);
  f.value(scene.lights.size());
  for (const Light& l : scene.lights) add(f, l);
  f.value(scene.lightFalloff);
  const Camera camera = sceneCamera(scene);
  f.value(camera.worldFromCamera), f.value(camera.projection), f.value(camera.yfov);
  f.value(camera.ymag), f.value(camera.znear), f.value(camera.zfar);
  f.value(scene.ambient), f.value(scene.background);
  return f.hash();
}

}  // namespace illum::choice
