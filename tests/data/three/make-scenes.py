#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes the glTF scenes of the three.js comparison (tests/browser/compare_three.sh): a floor
# and a sphere, diffuse only (k_a 0, k_d 1/pi, k_s 0: glTF's Lambert term), each lit by one
# KHR_lights_punctual light, with glTF's falloff. Run it here to regenerate them:
#   python3 tests/data/three/make-scenes.py
import base64, json, math, os, struct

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

def scene(light, node):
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
    lambert = {'k_ambient': 0, 'k_diffuse': 1 / math.pi, 'k_specular': 0}
    look = [-0.2297529, 0, 0, 0.9732489]  # down 26.6 degrees
    node['extensions'] = {'KHR_lights_punctual': {'light': 0}}
    return {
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
for name, (light, node) in scenes.items():
    with open(os.path.join(here, name + '.gltf'), 'w') as out:
        json.dump(scene(light, node), out, indent=1)
        out.write('\n')
