"""Moves every inline binary DataArray of a VTU (as meshio writes it, possibly zlib-compressed)
into an AppendedData section, raw or base64, the way VTK/ParaView write files.
usage: vtu_to_appended.py IN.vtu OUT.vtu raw|base64"""
import base64
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np

src, dst, encoding = sys.argv[1:4]
tree = ET.parse(src)
root = tree.getroot()
header = np.dtype(np.uint32 if root.get("header_type", "UInt32") == "UInt32" else np.uint64)
compressed = root.get("compressor") is not None
chunks = []  # (bytes of the header, bytes of the data) per array
for da in root.iter("DataArray"):
    if da.get("format") != "binary":
        continue
    text = "".join(da.text.split())
    one = math.ceil(header.itemsize / 3) * 4
    if compressed:
        nb = int(np.frombuffer(base64.b64decode(text[:one])[: header.itemsize], header)[0])
        hchars = math.ceil((3 + nb) * header.itemsize / 3) * 4
        head, data = base64.b64decode(text[:hchars]), base64.b64decode(text[hchars:])
    else:
        raw = base64.b64decode(text)
        head, data = raw[: header.itemsize], raw[header.itemsize:]
    da.set("format", "appended")
    da.text = None
    chunks.append((da, head, data))
offset = 0
payload = b""
for da, head, data in chunks:
    da.set("offset", str(offset))
    piece = head + data if encoding == "raw" else (base64.b64encode(head) + base64.b64encode(data))
    payload += piece
    offset += len(piece)
appended = ET.SubElement(root, "AppendedData", {"encoding": encoding})
appended.text = "@@PAYLOAD@@"
text = ET.tostring(root, encoding="unicode")
before, after = text.split("@@PAYLOAD@@")
with open(dst, "wb") as f:
    f.write(b'<?xml version="1.0"?>\n' + before.encode() + b"\n_" + payload + b"\n" + after.encode())
