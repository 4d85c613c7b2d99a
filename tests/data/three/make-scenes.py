#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes the glTF scenes of the three.js comparison (tests/browser/compare_three.sh): a floor
# and a sphere, diffuse only (k_a 0, k_d 1/pi, k_s 0: glTF's Lambert term), each lit by one
# KHR_lights_punctual light, with glTF's falloff. Run it here to regenerate them:
#   python3 tests/data/three/make-scenes.py
import base64, json, math, os, struct, zlib

def sphere(radius, segments, rings, center):
    positions, normals, indices = [], [], []
    for r in range(rings + 1):
        phi = math.pi * r / rings
        for s in range(segments + 1):
            theta = 2 * math.pi * s / segments
            n = (math.sin(phi) * math.cos(theta), math.cos(phi), math.sin(phi) * math.sin(theta))
            normals.append(n)
            positions.append(tuple(center[i] + radius * n[i] for i in range(3)))
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            indices += [a, a + 1, b, a + 1, b + 1, b]
    return positions, normals, indices

def floor(size, cells):
    positions, normals, indices = [], [], []
    for i in range(cells + 1):
        for j in range(cells + 1):
            positions.append((size * (j / cells - 0.5), 0.0, size * (i / cells - 0.5)))
            normals.append((0.0, 1.0, 0.0))
    for i in range(cells):
        for j in range(cells):
            a = i * (cells + 1) + j
            indices += [a, a + cells + 1, a + 1, a + 1, a + cells + 1, a + cells + 2]
    return positions, normals, indices

def png(width, height, rgb):
    def chunk(kind, data):
        return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data))
    rows = b''.join(b'\0' + b''.join(bytes(rgb(x, y)) for x in range(width)) for y in range(height))
    return (b'\x89PNG\r\n\x1a\n' +
            chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))

def checker(x, y):
    dark = (x + y) % 2
    return (60, 90, 40 * x % 256) if dark else (230, 200, 30 * y % 256)

def scene(light, node, textured=False):
    meshes = [floor(6.0, 8), sphere(0.6, 48, 24, (0.4, 0.6, -0.3))]
    data, accessors, views, gltf_meshes = b'', [], [], []
    for m, (positions, normals, indices) in enumerate(meshes):
        for values, kind in ((positions, 'VEC3'), (normals, 'VEC3'), (indices, 'SCALAR')):
            offset = len(data)
            if kind == 'SCALAR':
                data += struct.pack('<%dI' % len(values), *values)
                accessors.append({'bufferView': len(views), 'componentType': 5125,
                                  'count': len(values), 'type': 'SCALAR'})
            else:
                flat = [c for v in values for c in v]
                data += struct.pack('<%df' % len(flat), *flat)
                accessor = {'bufferView': len(views), 'componentType': 5126,
                            'count': len(values), 'type': 'VEC3'}
                if values is positions:
                    accessor['min'] = [min(v[i] for v in values) for i in range(3)]
                    accessor['max'] = [max(v[i] for v in values) for i in range(3)]
                accessors.append(accessor)
            views.append({'buffer': 0, 'byteOffset': offset, 'byteLength': len(data) - offset})
        gltf_meshes.append({'primitives': [{'attributes': {'POSITION': 3 * m, 'NORMAL': 3 * m + 1},
                                            'indices': 3 * m + 2, 'material': m}]})
    if textured:
        # The floor's texture coordinates (two repeats of the texture) and the ball's COLOR_0.
        positions, normals, _ = meshes[0]
        extra = [([((p[0] + 3) / 3, (p[2] + 3) / 3) for p in positions], 'VEC2', 0),
                 ([(0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.5 + 0.5 * n[2], 1) for n in meshes[1][1]],
                  'VEC4', 1)]
        for values, kind, m in extra:
            offset = len(data)
            flat = [c for v in values for c in v]
            data += struct.pack('<%df' % len(flat), *flat)
            accessors.append({'bufferView': len(views), 'componentType': 5126,
                              'count': len(values), 'type': kind})
            views.append({'buffer': 0, 'byteOffset': offset, 'byteLength': len(data) - offset})
            gltf_meshes[m]['primitives'][0]['attributes']['TEXCOORD_0' if m == 0 else 'COLOR_0'] = \
                len(accessors) - 1
    lambert = {'k_ambient': 0, 'k_diffuse': 1 / math.pi, 'k_specular': 0}
    look = [-0.2297529, 0, 0, 0.9732489]  # down 26.6 degrees
    node['extensions'] = {'KHR_lights_punctual': {'light': 0}}
    gltf = {
        'asset': {'version': '2.0', 'generator': 'tests/data/three/make-scenes.py'},
        'extensionsUsed': ['KHR_lights_punctual'],
        'scene': 0,
        'scenes': [{'nodes': [0, 1, 2, 3], 'extras': {'illum': {'lights': 'gltf', 'ambient': 0}}}],
        'nodes': [{'mesh': 0}, {'mesh': 1},
                  {'camera': 0, 'translation': [0, 3.2, 5.6], 'rotation': look}, node],
        'cameras': [{'type': 'perspective', 'perspective': {'yfov': 0.75, 'znear': 0.1, 'zfar': 50}}],
        'meshes': gltf_meshes,
        'materials': [
            {'name': 'floor', 'pbrMetallicRoughness': {'baseColorFactor': [0.8, 0.8, 0.8, 1],
             'metallicFactor': 0}, 'extras': {'illum': lambert}},
            {'name': 'ball', 'pbrMetallicRoughness': {'baseColorFactor': [0.9, 0.5, 0.2, 1],
             'metallicFactor': 0}, 'extras': {'illum': lambert}}],
        'extensions': {'KHR_lights_punctual': {'lights': [light]}},
        'buffers': [{'byteLength': len(data), 'uri': 'data:application/octet-stream;base64,' +
                     base64.b64encode(data).decode()}],
        'bufferViews': views,
        'accessors': accessors,
    }
    if textured:
        image = png(8, 8, checker)
        gltf['images'] = [{'uri': 'data:image/png;base64,' + base64.b64encode(image).decode()}]
        gltf['samplers'] = [{'magFilter': 9729, 'minFilter': 9987, 'wrapS': 10497, 'wrapT': 10497}]
        gltf['textures'] = [{'sampler': 0, 'source': 0}]
        gltf['materials'][0]['pbrMetallicRoughness']['baseColorFactor'] = [1, 1, 1, 1]
        gltf['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': 0}
    return gltf

here = os.path.dirname(os.path.abspath(__file__))
down = [-0.7071068, 0, 0, 0.7071068]  # -Z turned to -Y
scenes = {
    'point': ({'type': 'point', 'color': [1, 0.9, 0.8], 'intensity': 3},
              {'translation': [-0.8, 1.3, 0.6]}),
    'point-range': ({'type': 'point', 'color': [1, 0.9, 0.8], 'intensity': 3, 'range': 3.5},
                    {'translation': [-0.8, 1.3, 0.6]}),
    'spot': ({'type': 'spot', 'color': [0.8, 0.9, 1], 'intensity': 8,
              'spot': {'innerConeAngle': 0.42, 'outerConeAngle': 0.5}},
             {'translation': [0.2, 2.6, 0.2], 'rotation': down}),
    'directional': ({'type': 'directional', 'color': [1, 0.95, 0.9], 'intensity': 1.6},
                    {'rotation': [-0.4304593, 0.3303661, 0.1774022, 0.8191520]}),
}
scenes['textured'] = scenes['directional']
for name, (light, node) in scenes.items():
    with open(os.path.join(here, name + '.gltf'), 'w') as out:
        json.dump(scene(light, dict(node), name == 'textured'), out, indent=1)
        out.write('\n')

# Two Khronos sample models from the corpus (tests/data/corpus/SOURCES.md: BoxTextured, CC BY
# 4.0, donated by Cesium; BoxVertexColors, CC0, Marco Hutter), each with a camera, a sun and the
# Lambert constants added, and nothing else changed: "-lit" copies for the three.js comparison.
def look_at(eye, target):
    f = [target[i] - eye[i] for i in range(3)]
    n = math.sqrt(sum(c * c for c in f))
    back = [-c / n for c in f]  # the camera's +Z
    right = [back[2], 0.0, -back[0]]  # up x back, up = +Y
    n = math.sqrt(sum(c * c for c in right))
    right = [c / n for c in right]
    up = [back[1] * right[2] - back[2] * right[1], back[2] * right[0] - back[0] * right[2],
          back[0] * right[1] - back[1] * right[0]]
    m = [right, up, back]  # columns
    w = math.sqrt(max(0.0, 1 + m[0][0] + m[1][1] + m[2][2])) / 2
    return [(m[1][2] - m[2][1]) / (4 * w), (m[2][0] - m[0][2]) / (4 * w),
            (m[0][1] - m[1][0]) / (4 * w), w]

corpus = os.path.join(here, '..', 'corpus', 'valid')
for name, center in (('BoxTextured', (0, 0, 0)), ('BoxVertexColors', (0.5, 0.5, 0.5))):
    with open(os.path.join(corpus, name + '.gltf')) as source:
        gltf = json.load(source)
    eye = [center[0] + 1.7, center[1] + 1.4, center[2] + 2.3]
    lambert = {'k_ambient': 0, 'k_diffuse': 1 / math.pi, 'k_specular': 0}
    first = len(gltf['nodes'])
    gltf['nodes'] += [
        {'camera': 0, 'translation': eye, 'rotation': look_at(eye, center)},
        {'rotation': [-0.4304593, 0.3303661, 0.1774022, 0.8191520],
         'extensions': {'KHR_lights_punctual': {'light': 0}}}]
    gltf['cameras'] = [{'type': 'perspective', 'perspective': {'yfov': 0.75, 'znear': 0.1, 'zfar': 50}}]
    gltf['scenes'][0]['nodes'] += [first, first + 1]
    gltf['scenes'][0]['extras'] = {'illum': {'lights': 'gltf', 'ambient': 0}}
    gltf['extensionsUsed'] = gltf.get('extensionsUsed', []) + ['KHR_lights_punctual']
    gltf.setdefault('extensions', {})['KHR_lights_punctual'] = {
        'lights': [{'type': 'directional', 'color': [1, 0.95, 0.9], 'intensity': 2.4}]}
    if 'materials' not in gltf:  # BoxVertexColors: glTF's default material, white
        gltf['materials'] = [{'pbrMetallicRoughness': {'metallicFactor': 0}}]
        for mesh in gltf['meshes']:
            for primitive in mesh['primitives']:
                primitive['material'] = 0
    for material in gltf['materials']:
        material['extras'] = {'illum': lambert}
        material.setdefault('pbrMetallicRoughness', {})['metallicFactor'] = 0
    gltf['asset']['extras'] = {'illum': 'tests/data/three/make-scenes.py: ' + name +
                               '.gltf from tests/data/corpus with a camera, a sun and Lambert '
                               'constants added'}
    with open(os.path.join(here, name + '-lit.gltf'), 'w') as out:
        json.dump(gltf, out, indent=1)
        out.write('\n')
