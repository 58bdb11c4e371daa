"""Opens an .msh file with Gmsh's own API and prints JSON: the hexahedra (type 5) per volume
entity with their physical groups and names, and the minimum Jacobian determinant Gmsh computes
at the 8 corners of every hex (positive when Gmsh agrees the node order is valid).
usage: read_back_gmsh.py MESH.msh"""
import json
import sys

import gmsh

gmsh.initialize(["-noenv"])
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(sys.argv[1])
result = {"volumes": [], "nodes": len(gmsh.model.mesh.getNodes()[0])}
corners = [-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1]
for dim, tag in gmsh.model.getEntities(3):
    phys = [int(p) for p in gmsh.model.getPhysicalGroupsForEntity(dim, tag)]
    names = [gmsh.model.getPhysicalName(3, p) for p in phys]
    types, tags, _ = gmsh.model.mesh.getElements(dim, tag)
    count = 0
    min_det = None
    for t, tg in zip(types, tags):
        if t != 5:
            raise SystemExit(f"unexpected element type {t}")
        count += len(tg)
        _, dets, _ = gmsh.model.mesh.getJacobians(5, corners, tag)
        if len(dets):
            d = min(dets)
            min_det = float(d) if min_det is None else min(min_det, float(d))
    result["volumes"].append({"tag": int(tag), "physical": phys, "names": names, "hexahedra": count, "min_det": min_det})
gmsh.finalize()
print(json.dumps(result))
