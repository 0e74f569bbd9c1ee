#!/usr/bin/env python3
"""Large glTF documents for the linear-time benchmark (issue 16), made from samples/wave.gltf:

    make-large-gltf.py animations N OUT.gltf   the wave's animation N times (wave0 .. waveN-1),
                                              sharing its accessors
    make-large-gltf.py nodes N OUT.gltf        the wave plus N empty nodes, each a scene root

Work per animation, node or channel must be linear: a run on 2 N of them may take about twice
as long as on N (bench/run-benchmarks compares the two in the same run).
"""

import copy
import json
import os
import sys

kind, count, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
sample = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "samples", "wave.gltf")
with open(sample) as f:
    doc = json.load(f)
if kind == "animations":
    template = doc["animations"][0]
    doc["animations"] = []
    for i in range(count):
        animation = copy.deepcopy(template)
        animation["name"] = f"wave{i}"
        doc["animations"].append(animation)
elif kind == "nodes":
    first = len(doc["nodes"])
    doc["nodes"].extend({"name": f"extra{i}"} for i in range(count))
    doc["scenes"][0]["nodes"].extend(range(first, first + count))
else:
    sys.exit("expected 'animations' or 'nodes'")
with open(out, "w") as f:
    json.dump(doc, f, separators=(",", ":"))
