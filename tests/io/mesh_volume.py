"""Independent volume / triangle count of mesh files (meshio + numpy), for the io tests.

usage: mesh_volume.py FILE...   prints one JSON object {file: {triangles, volume, area}}
Volumes are the divergence-theorem sum over the triangles as meshio reads them (no
welding, no repair), so they check symhex's reader, not the other way round.
"""
import json
import sys

import meshio
import numpy as np

out = {}
for path in sys.argv[1:]:
    m = meshio.read(path)
    p = np.asarray(m.points, dtype=float)
    tris = [np.asarray(c.data) for c in m.cells if c.type == "triangle"]
    t = np.concatenate(tris) if tris else np.zeros((0, 3), dtype=int)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    ctr = (p.min(axis=0) + p.max(axis=0)) / 2
    vol = float(np.einsum("ij,ij->i", a - ctr, np.cross(b - ctr, c - ctr)).sum() / 6.0)
    area = float(np.linalg.norm(np.cross(b - a, c - a), axis=1).sum() / 2.0)
    out[path] = {"triangles": int(len(t)), "volume": vol, "area": area}
print(json.dumps(out))
