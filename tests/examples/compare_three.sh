#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A glTF scene in illum and in three.js, which implements KHR_lights_punctual itself, as CTest
# runs it:
#   compare_three.sh SCENE.gltf [illum compare thresholds...]
# illum renders SCENE with the phong program (the scenes set k_d = 1/pi, k_a = k_s = 0: glTF's
# Lambert term), examples/three/gltf-lambert.html renders it with three's MeshLambertMaterial,
# both sRGB at 320x240, and `illum compare` holds them within the thresholds given (docs/model.md,
# section 7, says why each is what it is). The tools come from the environment CTest sets.
set -euo pipefail
scene=$1
shift
name=$(basename "$scene" .gltf)
work=$ILLUM_EXAMPLE_OUTPUT/three-gltf-$name
rm -rf "$work"
mkdir -p "$work/www/examples/three"
"$ILLUM_EXECUTABLE" render "$scene" --model phong --size 320x240 --srgb --out "$work/illum" \
  >/dev/null
[[ -d $ILLUM_SOURCE_DIR/examples/three/node_modules/three ]] || {
  echo "compare_three.sh: examples/three/node_modules is missing: run scripts/setup --tests" >&2
  exit 1
}
cp -r "$ILLUM_SOURCE_DIR/examples/common" "$work/www/examples/"
cp "$ILLUM_SOURCE_DIR/examples/three/gltf-lambert.html" "$work/www/examples/three/"
ln -s "$ILLUM_SOURCE_DIR/examples/three/node_modules" "$work/www/examples/three/node_modules"
cp "$(dirname "$scene")"/* "$work/www/"
mkdir -p "$work/three"
timeout 150 "$ILLUM_NODE" "$ILLUM_SOURCE_DIR/tests/browser/render_page.mjs" --root "$work/www" \
  --page "examples/three/gltf-lambert.html?scene=/$name.gltf&size=320x240" \
  --out "$work/three/phong-0000.png" --timeout 90 >/dev/null
"$ILLUM_EXECUTABLE" compare "$work/illum/phong-0000.png" "$work/three/phong-0000.png" \
  --thresholds-only "$@" --diff "$work/diff"
