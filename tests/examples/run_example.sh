#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One example host against the CPU reference, as CTest runs it:
#   run_example.sh HOST PROGRAM LIGHTS
# HOST is gl33, vulkan, webgl2, three (RawShaderMaterial), three-shader (ShaderMaterial),
# three-linear (ShaderMaterial, outputColorSpace linear) or three-composer (ShaderMaterial
# through EffectComposer, RenderPass and OutputPass), three-lights (the library lit by three's
# own lights, examples/three/lights-bridge.js; three-lights-linear: under a linear output) or
# babylon (Babylon.js ShaderMaterial), playcanvas (PlayCanvas ShaderMaterial) or npm (the
# webgl2 page with the programs imported from the npm package, installed into a fresh project
# with npm install and bundled by esbuild).
# It writes the scene (examples/common/write_scene), renders it with the CPU reference
# (reference_frame: float64, independent of the exported GLSL, so a bug in the lighting
# library shows), exports the host's shaders with `illum export-shaders`, runs the host, and
# compares the two frames with example_compare. The tools come from the environment CTest sets
# (tests/CMakeLists.txt).
set -euo pipefail
host=$1 program=$2 lights=$3
work=$ILLUM_EXAMPLE_OUTPUT/$host-$program-$lights
rm -rf "$work"
mkdir -p "$work"
"$ILLUM_WRITE_SCENE" "$work/scene.gltf" "$lights"

srgb=()
case $host in
  gl33) target=glsl330 ;;
  vulkan) target=vulkan ;;
  webgl2) target=es300 ;;
  babylon) target=es300 srgb=(--srgb) ;;  # the page asks for sRGB through Babylon's defines
  playcanvas) target=playcanvas srgb=(--srgb) ;;  # and through PlayCanvas's
  npm) target=npm ;;
  three | three-shader | three-composer | three-lights) target=three srgb=(--srgb) ;;  # sRGB
  three-linear | three-lights-linear) target=three ;;  # outputColorSpace linear: as they are
  *) echo "run_example.sh: unknown host $host" >&2; exit 2 ;;
esac
"$ILLUM_REFERENCE_FRAME" "$work/scene.gltf" "$program" 320x240 "$work/reference.png" "${srgb[@]}"
part=programs
[[ $host != three-lights* ]] || part=library
"$ILLUM_EXECUTABLE" export-shaders --target "$target" --part "$part" --lights "$lights" \
  --out "$work/shaders" >/dev/null
if [[ $host == npm ]]; then
  # A fresh project, as a user starts one: the package installed from its folder, a page
  # script that imports it, bundled by esbuild (pinned in tests/browser).
  mkdir -p "$work/project"
  echo '{ "name": "illum-npm-host", "private": true, "type": "module" }' >"$work/project/package.json"
  (cd "$work/project" && npm install --offline --no-audit --no-fund --silent "$work/shaders")
  echo "import { es300 } from 'illum-shaders'; window.illumSources = es300.programs;" \
    >"$work/project/main.js"
  "$ILLUM_SOURCE_DIR/tests/browser/node_modules/.bin/esbuild" "$work/project/main.js" --bundle \
    --format=iife --log-level=warning --outfile="$work/bundle.js"
fi

frame=$work/$host.png
case $host in
  gl33) timeout 60 "$ILLUM_GL33_HOST" "$work/shaders" "$program" "$lights" "$frame" ;;
  vulkan)
    for stage in vert frag; do  # the SPIR-V is valid for Vulkan 1.0 before any driver sees it
      "$ILLUM_SPIRV_VAL" --target-env vulkan1.0 "$work/shaders/$program.$stage.spv"
    done
    timeout 60 "$ILLUM_VULKAN_HOST" "$work/shaders" "$program" "$lights" "$frame" ;;
  *)
    # The browser pages are served from a folder holding the examples, the scene and the
    # shaders, as a user would lay them out.
    www=$work/www
    mkdir -p "$www/examples"
    cp -r "$ILLUM_SOURCE_DIR/examples/common" "$www/examples/"
    page=webgl2 material=raw output=canvas
    [[ $host == webgl2 || $host == npm ]] || page=three
    [[ $host != babylon && $host != playcanvas ]] || page=$host
    [[ $host == three || $host == webgl2 || $host == babylon || $host == playcanvas ]] ||
      material=shader
    [[ $host != three-linear && $host != three-lights-linear ]] || output=linear
    [[ $host != three-composer ]] || output=composer
    [[ $host != three-lights* ]] || material=lights
    mkdir -p "$www/examples/$page"
    cp "$ILLUM_SOURCE_DIR/examples/$page/"*.html "$www/examples/$page/"
    [[ $page != three ]] || cp "$ILLUM_SOURCE_DIR/examples/three/lights-bridge.js" "$www/examples/three/"
    if [[ $page == three || $page == babylon || $page == playcanvas ]]; then  # npm ci's engine
      [[ -d $ILLUM_SOURCE_DIR/examples/$page/node_modules ]] || {
        echo "run_example.sh: examples/$page/node_modules is missing: run scripts/setup --tests" >&2
        exit 1
      }
      ln -s "$ILLUM_SOURCE_DIR/examples/$page/node_modules" "$www/examples/$page/node_modules"
    fi
    [[ -d $ILLUM_SOURCE_DIR/tests/browser/node_modules/puppeteer-core ]] || {
      echo "run_example.sh: tests/browser/node_modules is missing: run scripts/setup --tests" >&2
      exit 1
    }
    mv "$work/shaders" "$www/shaders"
    if [[ $host == npm ]]; then  # the bundle runs first; the page then takes its programs
      mv "$work/bundle.js" "$www/bundle.js"
      sed -i 's|<script type="module">|<script src="/bundle.js"></script>\n&|' \
        "$www/examples/webgl2/index.html"
    fi
    cp "$work/scene.gltf" "$www/scene.gltf"
    query="scene=/scene.gltf&shaders=/shaders/&program=$program&size=320x240&ui=0&material=$material&output=$output"
    timeout 150 "$ILLUM_NODE" "$ILLUM_SOURCE_DIR/tests/browser/render_page.mjs" --root "$www" \
      --page "examples/$page/index.html?$query" --out "$frame" --timeout 90 ;;
esac
"$ILLUM_EXAMPLE_COMPARE" "$work/reference.png" "$frame" "$host $program, $lights light(s)"
