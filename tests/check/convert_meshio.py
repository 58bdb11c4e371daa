"""Re-writes a mesh with meshio in one of its variants, so our reader is tested on files written
by another tool. usage: convert_meshio.py IN OUT VARIANT
VARIANT: vtu-ascii | vtu-base64 | vtu-zlib | msh-ascii | msh-binary"""
import sys

import meshio

src, dst, variant = sys.argv[1:4]
m = meshio.read(src)
if variant == "vtu-ascii":
    meshio.write(dst, m, file_format="vtu", binary=False)
elif variant == "vtu-base64":
    meshio.write(dst, m, file_format="vtu", binary=True, compression=None)
elif variant == "vtu-zlib":
    meshio.write(dst, m, file_format="vtu", binary=True, compression="zlib")
elif variant == "msh-ascii":
    meshio.write(dst, m, file_format="gmsh", binary=False)
elif variant == "msh-binary":
    meshio.write(dst, m, file_format="gmsh", binary=True)
else:
    raise SystemExit("unknown variant " + variant)
