// SPDX-License-Identifier: MIT
// What illum takes from a scene at most, apart from the scene itself: the shader assembly and
// the options need the numbers and nothing else of scene.h.
#pragma once

#include <cstddef>

namespace illum {

inline constexpr std::size_t kMaxLights = 16;

// Base colour textures: at most this many per scene, and this many texels (width times height)
// in all, checked on each image's header before it is decoded: 32 Mi texels are 128 MiB of
// RGBA, a third more on the GPU with the mipmaps.
inline constexpr std::size_t kMaxTextures = 64;
inline constexpr std::size_t kMaxTexels = std::size_t(32) << 20;

// The shaders compute in float (largest 3.4e38). The largest material constant, shininess,
// ambient or light intensity a scene may hold; far beyond any real scene.
inline constexpr double kMaxShadingValue = 1e30;
// The sharpest lobe a glTF roughness maps to (roughness below about 0.12): a sharper one would
// be a highlight no pixel resolves.
inline constexpr double kMaxPbrShininess = 10000.0;
// The largest coordinate (a vertex in the world, a light, the camera): the shaders square
// distances, and 1e18 squared is still 1e36.
inline constexpr double kMaxCoordinate = 1e18;
// The brightest value any pixel may reach, k_a I_a + sum over lights of I_in (k_d + k_s f(n)),
// with the larger normalization f(n) = (n + 2) / (2 pi): every partial sum stays finite.
inline constexpr double kMaxRadiance = 1e37;

}  // namespace illum
