#!/usr/bin/env python3
"""Writes the small glTF files the glTF reader tests use into tests/data/gltf.

good/    one feature each (STEP, CUBICSPLINE, normalized rotations, sparse, byteStride, times not
         starting at 0, matrix/unnamed/duplicate nodes, an external .bin, a .glb).
broken/  one defect each; tests/io/gltf_validate_test.cpp asserts the exact message of each.

Buffers are embedded as base64 data URIs (except where the file is about URIs) so every file is
readable JSON. Run from anywhere: python3 scripts/make-gltf-test-files.py
"""

import base64
import copy
import json
import math
import pathlib
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data" / "gltf"
FLOAT, BYTE, UBYTE, SHORT, USHORT, UINT = 5126, 5120, 5121, 5122, 5123, 5125
PACK = {FLOAT: "f", BYTE: "b", UBYTE: "B", SHORT: "h", USHORT: "H", UINT: "I"}
WIDTH = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}


class Doc:
    """A glTF document under construction with one binary buffer."""

    def __init__(self):
        self.bin = bytearray()
        self.json = {"asset": {"version": "2.0", "generator": "make-gltf-test-files.py"},
                     "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "buffers": [],
                     "bufferViews": [], "accessors": [], "animations": []}

    def node(self, name=None, parent=None, **fields):
        node = dict(fields)
        if name is not None:
            node["name"] = name
        self.json["nodes"].append(node)
        index = len(self.json["nodes"]) - 1
        if parent is None:
            self.json["scenes"][0]["nodes"].append(index)
        else:
            self.json["nodes"][parent].setdefault("children", []).append(index)
        return index

    def view(self, data, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            view["byteStride"] = stride
        self.bin += data
        self.json["bufferViews"].append(view)
        return len(self.json["bufferViews"]) - 1

    def accessor(self, values, kind="SCALAR", ctype=FLOAT, normalized=False, view=None,
                 offset=0, count=None, bounds=False):
        """values: a flat list; a new tightly packed view unless `view` is given."""
        if view is None:
            view = self.view(struct.pack("<%d%s" % (len(values), PACK[ctype]), *values))
        accessor = {"bufferView": view, "componentType": ctype, "type": kind,
                    "count": count if count is not None else len(values) // WIDTH[kind]}
        if offset:
            accessor["byteOffset"] = offset
        if normalized:
            accessor["normalized"] = True
        if bounds:
            accessor["min"] = [min(values)]
            accessor["max"] = [max(values)]
        self.json["accessors"].append(accessor)
        return len(self.json["accessors"]) - 1

    def animation(self, name, channels):
        """channels: (node, path, times, values, interpolation, output options) tuples."""
        animation = {"samplers": [], "channels": []}
        if name:
            animation["name"] = name
        for node, path, times, values, interpolation, options in channels:
            kind = {"rotation": "VEC4", "weights": "SCALAR"}.get(path, "VEC3")
            sampler = {"input": self.accessor(times, bounds=True),
                       "output": self.accessor(values, kind, **options)}
            if interpolation != "LINEAR":
                sampler["interpolation"] = interpolation
            animation["samplers"].append(sampler)
            animation["channels"].append({"sampler": len(animation["samplers"]) - 1,
                                          "target": {"node": node, "path": path}})
        self.json["animations"].append(animation)

    def gltf(self, uri=None):
        out = copy.deepcopy(self.json)
        out["buffers"] = [{"byteLength": len(self.bin), "uri": uri or (
            "data:application/octet-stream;base64," + base64.b64encode(self.bin).decode())}]
        return out

    def glb(self):
        out = copy.deepcopy(self.json)
        out["buffers"] = [{"byteLength": len(self.bin)}]
        text = json.dumps(out, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        payload = bytes(self.bin) + b"\0" * (-len(self.bin) % 4)
        chunks = (struct.pack("<I4s", len(text), b"JSON") + text +
                  struct.pack("<I4s", len(payload), b"BIN\0") + payload)
        return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def write_json(path, document):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(document, indent=1) + "\n")


def two_joint_doc():
    """hips -> arm, one LINEAR translation channel on arm: the base of most broken files."""
    doc = Doc()
    hips = doc.node("hips")
    arm = doc.node("arm", hips, translation=[0.0, 1.0, 0.0])
    doc.animation("move", [(arm, "translation", [0.0, 0.5, 1.0],
                            [0, 1, 0, 1, 1, 0, 2, 1, 0], "LINEAR", {})])
    return doc, hips, arm


def quat_y(degrees):
    half = math.radians(degrees) / 2
    return [0.0, math.sin(half), 0.0, math.cos(half)]


def good_files():
    out = ROOT / "good"
    quarter = [0.0, 0.25, 0.5, 0.75, 1.0]
    spin = quat_y(0) + quat_y(30) + quat_y(60) + quat_y(90) + quat_y(120)

    # STEP translation keyed at 0, 0.5, 1 s; a LINEAR rotation keyed every 0.25 s sets 4 fps,
    # so samples fall between the STEP keys.
    doc = Doc()
    hips = doc.node("hips")
    arm = doc.node("arm", hips)
    doc.animation("steps", [(arm, "translation", [0.0, 0.5, 1.0],
                             [0, 0, 0, 1, 0, 0, 2, 0, 0], "STEP", {}),
                            (hips, "rotation", quarter, spin, "LINEAR", {})])
    write_json(out / "step.gltf", doc.gltf())
    (out / "step.glb").write_bytes(doc.glb())
    (out / "glb_named_gltf.gltf").write_bytes(doc.glb())  # the bytes, not the name, decide

    # CUBICSPLINE over [0, 2] s: value 0 -> 1 with out-tangent 3 at the first key, in-tangent 0
    # at the second; a rotation with zero tangents between 0 and 90 degrees about Y. A LINEAR
    # helper keyed every 0.5 s sets 2 fps.
    doc = Doc()
    hips = doc.node("hips")
    arm = doc.node("arm", hips)
    hand = doc.node("hand", arm)
    doc.animation("cubic", [
        (arm, "translation", [0.0, 2.0],
         [0, 0, 0, 0, 0, 0, 3, 0, 0] + [0, 0, 0, 1, 0, 0, 0, 0, 0], "CUBICSPLINE", {}),
        (hand, "rotation", [0.0, 2.0],
         [0] * 4 + quat_y(0) + [0] * 4 + [0] * 4 + quat_y(90) + [0] * 4, "CUBICSPLINE", {}),
        (hips, "translation", [0.0, 0.5, 1.0, 1.5, 2.0], [0] * 15, "LINEAR", {})])
    write_json(out / "cubic.gltf", doc.gltf())

    # Rotations as normalized SHORT (0 and 90 degrees about Y) and normalized BYTE (identity,
    # then (0, -128, 0, 127): -128 decodes to -1 per the spec's max(c / 127, -1), so the key is
    # -90 degrees about Y; -128 / 127 would be 0.45 degrees more).
    doc = Doc()
    hips = doc.node("hips")
    arm = doc.node("arm", hips)
    doc.animation("normalized", [
        (hips, "rotation", [0.0, 1.0], [0, 0, 0, 32767, 0, 23170, 0, 23170], "LINEAR",
         {"ctype": SHORT, "normalized": True}),
        (arm, "rotation", [0.0, 1.0], [0, 0, 0, 127, 0, -128, 0, 127], "LINEAR",
         {"ctype": BYTE, "normalized": True})])
    write_json(out / "normalized_rotation.gltf", doc.gltf())

    # Sparse: arm's translation has a zero base view with key 2 replaced by (5, 6, 7); hand's
    # has no bufferView at all (zeros) with key 1 replaced by (1, 2, 3).
    doc = Doc()
    hips = doc.node("hips")
    arm = doc.node("arm", hips)
    hand = doc.node("hand", arm)
    doc.animation("sparse", [(arm, "translation", [0.0, 1.0, 2.0], [0] * 9, "LINEAR", {}),
                             (hand, "translation", [0.0, 1.0, 2.0], [0] * 9, "LINEAR", {})])
    arm_output = doc.json["accessors"][doc.json["animations"][0]["samplers"][0]["output"]]
    arm_output["sparse"] = {"count": 1,
                            "indices": {"bufferView": doc.view(struct.pack("<H", 2)),
                                        "componentType": USHORT},
                            "values": {"bufferView": doc.view(struct.pack("<3f", 5, 6, 7))}}
    hand_output = doc.json["accessors"][doc.json["animations"][0]["samplers"][1]["output"]]
    del hand_output["bufferView"]
    hand_output["sparse"] = {"count": 1,
                             "indices": {"bufferView": doc.view(struct.pack("<B", 1)),
                                         "componentType": UBYTE},
                             "values": {"bufferView": doc.view(struct.pack("<3f", 1, 2, 3))}}
    write_json(out / "sparse.gltf", doc.gltf())

    # byteStride: key times and translations interleaved (time, x, y, z) in one 16-byte-stride
    # view, read through two accessors with byteOffset 0 and 4.
    doc = Doc()
    hips = doc.node("hips")
    arm = doc.node("arm", hips)
    rows = [(0.0, 1, 2, 3), (0.5, 4, 5, 6), (1.0, 7, 8, 9)]
    view = doc.view(b"".join(struct.pack("<4f", *row) for row in rows), stride=16)
    times = doc.accessor([r[0] for r in rows], view=view, bounds=True)
    values = doc.accessor([], "VEC3", view=view, offset=4, count=3)
    doc.json["animations"].append({"name": "strided",
                                   "samplers": [{"input": times, "output": values}],
                                   "channels": [{"sampler": 0,
                                                 "target": {"node": arm, "path": "translation"}}]})
    write_json(out / "strided.gltf", doc.gltf())

    # Uniform keys at a non-integer rate: every 0.03333 s (30.003 fps) for 125 keys, which the
    # snapped 30 fps grid misses by 0.4 ms at the end.
    doc = Doc()
    hips = doc.node("hips")
    keys = [k * 0.03333 for k in range(125)]
    doc.animation("frame_time", [(hips, "translation", keys,
                                  [v for k in range(125) for v in (k, 0, 0)], "LINEAR", {})])
    write_json(out / "non_integer_rate.gltf", doc.gltf())

    # Times that start at 1.5 s, and an animation without a name.
    doc = Doc()
    hips = doc.node("hips")
    doc.animation(None, [(hips, "translation", [1.5, 2.0, 2.5],
                          [0, 0, 0, 1, 0, 0, 2, 0, 0], "LINEAR", {})])
    write_json(out / "late_start.gltf", doc.gltf())

    # Hierarchy and names: node 0 is a child of node 2 (so the clip reorders), node 1 is
    # unnamed, nodes 2 and 3 share a name, node 3 has a matrix (translate (1, 2, 3), 90 degrees
    # about Z, scale 2).
    doc = Doc()
    doc.json["nodes"] = [{"name": "leaf"}, {}, {"name": "twin", "children": [0]},
                         {"name": "twin", "children": [2],
                          "matrix": [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1]}]
    doc.json["scenes"] = [{"nodes": [1, 3]}]
    doc.animation("wiggle", [(0, "rotation", [0.0, 1.0], quat_y(0) + quat_y(45), "LINEAR", {})])
    write_json(out / "hierarchy.gltf", doc.gltf())

    # Keys on no uniform grid (0, 0.1, 0.2037 s), x = 10 t: resampled at 10 fps.
    doc = Doc()
    hips = doc.node("hips")
    keys = [0.0, 0.1, 0.2037]
    doc.animation("uneven", [(hips, "translation", keys,
                              [v for t in keys for v in (10 * t, 0, 0)], "LINEAR", {})])
    write_json(out / "non_uniform.gltf", doc.gltf())

    # One key only: nothing to learn a rate from.
    doc = Doc()
    hips = doc.node("hips")
    doc.animation("pose", [(hips, "translation", [0.25], [1, 2, 3], "LINEAR", {})])
    write_json(out / "single_key.gltf", doc.gltf())

    # The buffer in a .bin file next to the .gltf.
    doc, _, _ = two_joint_doc()
    (out / "external.bin").write_bytes(bytes(doc.bin))
    write_json(out / "external.gltf", doc.gltf(uri="external.bin"))


def broken_files():
    out = ROOT / "broken"

    def mutate(name, change):
        doc, hips, arm = two_joint_doc()
        document = doc.gltf()
        change(document)
        write_json(out / name, document)

    def set_in(*path_and_value):
        *path, value = path_and_value

        def change(document):
            target = document
            for key in path[:-1]:
                target = target[key]
            target[path[-1]] = value
        return change

    mutate("bad_sampler_index.gltf", set_in("animations", 0, "channels", 0, "sampler", 5))
    mutate("bad_accessor_index.gltf", set_in("animations", 0, "samplers", 0, "output", 99))
    mutate("bad_buffer_view_index.gltf", set_in("accessors", 1, "bufferView", 7))
    mutate("output_count_mismatch.gltf", set_in("accessors", 1, "count", 2))
    mutate("accessor_past_buffer_view.gltf", set_in("accessors", 1, "byteOffset", 16))
    mutate("buffer_view_past_buffer.gltf", set_in("bufferViews", 1, "byteLength", 400))
    mutate("channel_target_out_of_range.gltf",
           set_in("animations", 0, "channels", 0, "target", "node", 9))
    mutate("node_cycle.gltf", set_in("nodes", 1, "children", [0]))
    mutate("two_parents.gltf", lambda d: d["nodes"].append({"name": "other", "children": [1]}))
    mutate("child_out_of_range.gltf", set_in("nodes", 0, "children", [1, 4]))
    mutate("bad_interpolation.gltf",
           set_in("animations", 0, "samplers", 0, "interpolation", "SMOOTH"))
    mutate("cubic_count.gltf", set_in("animations", 0, "samplers", 0, "interpolation",
                                      "CUBICSPLINE"))
    mutate("wrong_output_type.gltf",
           lambda d: d["accessors"][1].update({"type": "VEC4", "count": 2}))
    mutate("huge_count_without_view.gltf", lambda d: d["accessors"][1].update(
        {"count": 1000000000}) or d["accessors"][1].pop("bufferView"))
    mutate("duplicate_target.gltf", lambda d: d["animations"][0]["channels"].append(
        copy.deepcopy(d["animations"][0]["channels"][0])))
    mutate("image_view_past_buffer.gltf", lambda d: d["bufferViews"][1].update(
        {"byteLength": 400}) or d.update({"images": [{"bufferView": 1, "mimeType": "image/png"}]}))
    mutate("uri_outside_folder.gltf", set_in("buffers", 0, "uri", "../outside.bin"))
    mutate("uri_outside_encoded.gltf", set_in("buffers", 0, "uri", "sub/%2E%2E/%2E%2E/outside.bin"))
    mutate("uri_absolute.gltf", set_in("buffers", 0, "uri", "/etc/hostname"))

    # Defects in the data itself: the buffer is rebuilt.
    def data(name, times, values, **options):
        doc = Doc()
        hips = doc.node("hips")
        arm = doc.node("arm", hips)
        kind = "rotation" if len(values) == 4 * len(times) else "translation"
        doc.animation("bad", [(arm, kind, times, values, "LINEAR", options)])
        write_json(out / name, doc.gltf())

    data("non_increasing_times.gltf", [0.0, 0.5, 0.5], [0] * 9)
    data("nan_value.gltf", [0.0, 0.5, 1.0], [0, 0, 0, 0, float("nan"), 0, 0, 0, 0])
    data("zero_quaternion.gltf", [0.0, 1.0], [0, 0, 0, 1, 0, 0, 0, 0])
    data("too_long.gltf", [0.0, 1.0e7], [0] * 6)

    doc = Doc()
    hips = doc.node("hips")
    doc.animation("bad", [(hips, "translation", [0.0, 1.0], [0] * 6, "LINEAR", {})])
    output = doc.json["accessors"][1]
    output["sparse"] = {"count": 1,
                        "indices": {"bufferView": doc.view(struct.pack("<H", 2)),
                                    "componentType": USHORT},
                        "values": {"bufferView": doc.view(struct.pack("<3f", 5, 6, 7))}}
    write_json(out / "sparse_index_past_count.gltf", doc.gltf())

    doc, _, _ = two_joint_doc()
    (out / "truncated.glb").write_bytes(doc.glb()[:100])
    text = json.dumps(doc.gltf(), indent=1)
    (out / "invalid_json.gltf").write_text(text[: text.index('"nodes"')] + '"nodes": [\n')

    (out / "json_named_glb.glb").write_text(text)
    (out / "number_overflow.gltf").write_text(text.replace('"count": 3', '"count": 1e500', 1))
    mutate("scene_lists_child.gltf", set_in("scenes", 0, "nodes", [0, 1]))

    # The file uri_outside_folder.gltf points at: present, so only the fence keeps it out.
    (ROOT / "outside.bin").write_bytes(bytes(doc.bin))


if __name__ == "__main__":
    good_files()
    broken_files()
