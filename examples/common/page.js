// SPDX-License-Identifier: MIT
//
// What the engine example pages share: the query they read (?scene= &program= &shaders=
// &size=), the exported files' text, the sRGB encoding an engine's clear colour needs, and
// the outcome the tests read: window.illumStatus 'done' with illumFrame (a PNG data URL) and
// illumRenderer, or 'error' with illumError.
export const query = new URLSearchParams(location.search);
export const program = query.get('program') ?? 'phong';
export const [width, height] = (query.get('size') ?? '640x480').split('x').map(Number);
const shaderDir = new URL(query.get('shaders') ?? 'shaders/', location.href);

// One exported file, by name, from the ?shaders= folder.
export async function shaderText(name) {
  const response = await fetch(new URL(name, shaderDir));
  if (!response.ok) throw new Error(`${name}: ${response.status}`);
  return response.text();
}

// (13), for a clear colour given as sRGB values: illum's background is linear.
export const srgb = (x) => (x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055);

export function webglRendererName(gl) {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
}

export function reportFrame(canvas, renderer) {
  window.illumRenderer = renderer;
  window.illumFrame = canvas.toDataURL('image/png');
  window.illumStatus = 'done';
}

export function reportError(error) {
  window.illumError = String(error?.stack ?? error);
  window.illumStatus = 'error';
}
