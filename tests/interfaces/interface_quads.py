# Area of the hex mesh's quads shared by hexes of two different components (interface quads).
# Usage: interface_quads.py MESH.vtu   -> prints "quads AREA"
import collections
import sys

import meshio
import numpy as np

m = meshio.read(sys.argv[1])
hexes = np.concatenate([cb.data for cb in m.cells if cb.type == "hexahedron"])
comp = np.concatenate(m.cell_data["component_id"])
faces = collections.defaultdict(list)
for h, hx in enumerate(hexes):
    for f in ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)):
        q = tuple(int(hx[k]) for k in f)
        faces[tuple(sorted(q))].append((h, q))
area, n = 0.0, 0
for key in sorted(faces):
    lst = faces[key]
    if len(lst) == 2 and comp[lst[0][0]] != comp[lst[1][0]]:
        q = m.points[list(lst[0][1])]
        area += 0.5 * np.linalg.norm(np.cross(q[2] - q[0], q[3] - q[1]))
        n += 1
print(n, repr(area))
