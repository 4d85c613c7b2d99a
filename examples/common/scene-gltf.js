// SPDX-License-Identifier: MIT
//
// Just enough glTF 2.0 for the WebGL2 example: one scene's nodes (TRS or matrix, children),
// the first mesh's first primitive (POSITION, NORMAL, indices), the first camera, the
// KHR_lights_punctual point lights and illum's extras. Buffers may be data: URIs or files.
// Also the built-in scene, the sphere of examples/common/scene.h, for when no file is given.

import * as m from './mat4.js';

const kComponents = { SCALAR: 1, VEC3: 3 };
const kArrays = { 5126: Float32Array, 5123: Uint16Array, 5125: Uint32Array };

function nodeMatrix(node) {
  if (node.matrix) return Float32Array.from(node.matrix);
  return m.fromTrs(node.translation ?? [0, 0, 0], node.rotation ?? [0, 0, 0, 1],
                   node.scale ?? [1, 1, 1]);
}

async function loadBuffer(buffer, base) {
  const response = await fetch(new URL(buffer.uri, base));
  if (!response.ok) throw new Error(`${buffer.uri}: ${response.status}`);
  return response.arrayBuffer();
}

function accessor(gltf, buffers, index) {
  const a = gltf.accessors[index];
  const view = gltf.bufferViews[a.bufferView];
  const Type = kArrays[a.componentType];
  if (!Type || view.byteStride) throw new Error(`accessor ${index}: only tight float, uint16, uint32`);
  return new Type(buffers[view.buffer], (view.byteOffset ?? 0) + (a.byteOffset ?? 0),
                  a.count * kComponents[a.type]);
}

// Returns { positions, normals, indices, model, view, yfov, znear, zfar, lights: [{position
// (world), intensity}], material: {baseColor, kAmbient, kDiffuse, kSpecular, shininess,
// normalized}, ambient, background }.
export async function loadGltf(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: ${response.status}`);
  const gltf = await response.json();
  const base = new URL(url, location.href);
  const buffers = await Promise.all(gltf.buffers.map((b) => loadBuffer(b, base)));
  const scene = { lights: [], model: m.identity(), view: null };
  const lightsOf = gltf.extensions?.KHR_lights_punctual?.lights ?? [];
  const visit = (index, parent) => {
    const node = gltf.nodes[index];
    const world = m.multiply(parent, nodeMatrix(node));
    if (node.mesh !== undefined && !scene.positions) {
      const primitive = gltf.meshes[node.mesh].primitives[0];
      scene.positions = accessor(gltf, buffers, primitive.attributes.POSITION);
      scene.normals = accessor(gltf, buffers, primitive.attributes.NORMAL);
      scene.indices = accessor(gltf, buffers, primitive.indices);
      scene.model = world;
      const material = gltf.materials?.[primitive.material ?? -1] ?? {};
      const c = material.pbrMetallicRoughness?.baseColorFactor ?? [1, 1, 1, 1];
      const x = material.extras?.illum ?? {};
      scene.material = { baseColor: c.slice(0, 3), kAmbient: x.k_ambient ?? 0.1,
                         kDiffuse: x.k_diffuse ?? 0.6, kSpecular: x.k_specular ?? 0.3,
                         shininess: x.shininess ?? 32, normalized: x.normalize ?? true };
    }
    if (node.camera !== undefined && !scene.view) {
      const camera = gltf.cameras[node.camera].perspective;
      scene.view = m.invert(world);
      scene.yfov = camera.yfov;
      scene.znear = camera.znear;
      scene.zfar = camera.zfar ?? 1000;
    }
    const light = node.extensions?.KHR_lights_punctual?.light;
    if (light !== undefined && lightsOf[light].type === 'point') {
      const l = lightsOf[light], color = l.color ?? [1, 1, 1], intensity = l.intensity ?? 1;
      scene.lights.push({ position: [world[12], world[13], world[14]],
                          intensity: color.map((v) => v * intensity) });
    }
    for (const child of node.children ?? []) visit(child, world);
  };
  const chosen = gltf.scenes[gltf.scene ?? 0];
  for (const index of chosen.nodes) visit(index, m.identity());
  const ambient = chosen.extras?.illum?.ambient ?? [1, 1, 1];
  scene.ambient = typeof ambient === 'number' ? [ambient, ambient, ambient] : ambient;
  scene.background = [0.08, 0.08, 0.1];  // illum's
  if (!scene.positions || !scene.view) throw new Error(`${url}: needs a mesh and a camera`);
  return scene;
}

// The built-in scene: scene.h's, with all four lights.
export function builtInScene() {
  const segments = 48, rings = 24, p = [], idx = [];
  for (let ring = 0; ring <= rings; ++ring) {
    const theta = Math.PI * ring / rings;
    for (let s = 0; s <= segments; ++s) {
      const phi = 2 * Math.PI * s / segments;
      p.push(Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi));
    }
  }
  for (let ring = 0; ring < rings; ++ring)
    for (let s = 0; s < segments; ++s) {
      const a = ring * (segments + 1) + s, b = a + segments + 1;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  const pitch = -Math.atan(1.2 / 3.4);
  const camera = m.fromTrs([0, 1.2, 3.4], [Math.sin(pitch / 2), 0, 0, Math.cos(pitch / 2)],
                           [1, 1, 1]);
  return {
    positions: new Float32Array(p), normals: new Float32Array(p), indices: new Uint16Array(idx),
    model: m.fromTrs([0, 0, 0], [0, 0, 0, 1], [1.2, 0.9, 1.0]), view: m.invert(camera),
    yfov: 0.7, znear: 0.1, zfar: 20,
    lights: [
      { position: [2, 2.5, 3], intensity: [0.8, 0.8, 0.8] },
      { position: [-3, 1, 1], intensity: [0.25, 0.35, 0.7] },
      { position: [0.5, -3, 2], intensity: [0.5, 0.4, 0.2] },
      { position: [1, 3, -2], intensity: [0.3, 0.6, 0.3] }],
    material: { baseColor: [0.8, 0.25, 0.2], kAmbient: 0.1, kDiffuse: 0.6, kSpecular: 0.3,
                shininess: 32, normalized: true },
    ambient: [1, 1, 1], background: [0.08, 0.08, 0.1],
  };
}
