"""Makes a structured hex mesh of a 2 x 1 x 1 box with Gmsh itself (extruded, recombined) and
saves it as MSH 4.1 with all elements, boundary quads included. usage: make_gmsh_box.py OUT [binary]"""
import sys

import gmsh

gmsh.initialize(["-noenv"])
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("box")
s = gmsh.model.occ.addRectangle(0, 0, 0, 2, 1)
gmsh.model.occ.synchronize()
gmsh.model.mesh.setTransfiniteSurface(s)
for c in gmsh.model.getBoundary([(2, s)]):
    gmsh.model.mesh.setTransfiniteCurve(abs(c[1]), 3)
gmsh.model.mesh.setRecombine(2, s)
gmsh.model.occ.extrude([(2, s)], 0, 0, 1, numElements=[2], recombine=True)
gmsh.model.occ.synchronize()
gmsh.model.addPhysicalGroup(3, [1], 7)
gmsh.model.setPhysicalName(3, 7, "box")
gmsh.model.addPhysicalGroup(2, [s], 8)
gmsh.model.mesh.generate(3)
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
gmsh.option.setNumber("Mesh.Binary", 1 if "binary" in sys.argv[2:] else 0)
gmsh.option.setNumber("Mesh.SaveAll", 1)
gmsh.write(sys.argv[1])
gmsh.finalize()
