#!/usr/bin/env python3
"""Generates the clips in samples/: a procedural walk (BVH) and a skinned wave (glTF).

Both are authored here from first principles, so they carry no third-party license:
- samples/walk.bvh: two gait cycles of a walk at 30 fps, centimetres, Mixamo-style names,
  rotation channels in X-Z-Y order. The legs are solved by sagittal two-bone IK from foot
  trajectories whose stance phase is fixed in the world, so the feet really plant.
- samples/wave.gltf: a box-skinned figure with Blender-style names (`upper_arm.R`) waving its
  right hand three times (one stroke out, one back each) while standing.

Run from anywhere: `python3 scripts/generate-samples.py`. Output is deterministic.
"""

import base64
import json
import math
import pathlib
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent
FPS = 30

# Skeleton in metres, T-pose at zero rotation: +Y up, the character faces +Z, its left is +X.
# (name, parent, offset); None parent = root. End sites are leaves named "*_end".
HIP_HEIGHT = 1.01
SKELETON = [
    ("Hips", None, (0.0, HIP_HEIGHT, 0.0)),
    ("Spine", "Hips", (0.0, 0.10, 0.0)),
    ("Chest", "Spine", (0.0, 0.15, 0.0)),
    ("Neck", "Chest", (0.0, 0.22, 0.0)),
    ("Head", "Neck", (0.0, 0.10, 0.0)),
    ("Head_end", "Head", (0.0, 0.18, 0.0)),
]
for side, sx in (("Left", 1.0), ("Right", -1.0)):
    SKELETON += [
        (f"{side}Shoulder", "Chest", (0.05 * sx, 0.18, 0.0)),
        (f"{side}Arm", f"{side}Shoulder", (0.12 * sx, 0.0, 0.0)),
        (f"{side}ForeArm", f"{side}Arm", (0.28 * sx, 0.0, 0.0)),
        (f"{side}Hand", f"{side}ForeArm", (0.26 * sx, 0.0, 0.0)),
        (f"{side}Hand_end", f"{side}Hand", (0.18 * sx, 0.0, 0.0)),
        (f"{side}UpLeg", "Hips", (0.09 * sx, -0.05, 0.0)),
        (f"{side}Leg", f"{side}UpLeg", (0.0, -0.45, 0.0)),
        (f"{side}Foot", f"{side}Leg", (0.0, -0.43, 0.0)),
        (f"{side}ToeBase", f"{side}Foot", (0.0, -0.06, 0.12)),
        (f"{side}ToeBase_end", f"{side}ToeBase", (0.0, 0.0, 0.07)),
    ]
THIGH, SHIN, ANKLE_HEIGHT = 0.45, 0.43, 0.08


def ordered_skeleton():
    """Joints with every parent before its children (depth first, as BVH nests them)."""
    children = {}
    for name, parent, _ in SKELETON:
        children.setdefault(parent, []).append(name)
    offsets = {name: offset for name, _, offset in SKELETON}
    parents = {name: parent for name, parent, _ in SKELETON}
    order = []

    def visit(name):
        order.append(name)
        for child in children.get(name, []):
            visit(child)

    visit("Hips")
    return order, parents, offsets, children


def smoothstep(x):
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def leg_ik(hip_to_ankle_forward, hip_to_ankle_down):
    """Sagittal two-bone IK. Returns forward swing angles (radians) of thigh and knee bend."""
    reach = math.hypot(hip_to_ankle_forward, hip_to_ankle_down)
    reach = min(reach, 0.999 * (THIGH + SHIN))
    towards = math.atan2(hip_to_ankle_forward, hip_to_ankle_down)
    at_hip = math.acos((THIGH**2 + reach**2 - SHIN**2) / (2 * THIGH * reach))
    at_knee = math.acos((THIGH**2 + SHIN**2 - reach**2) / (2 * THIGH * SHIN))
    return towards + at_hip, math.pi - at_knee


# --- the walk -------------------------------------------------------------------------------
CYCLE_S, STRIDE_M, STANCE = 1.0, 1.0, 0.62
WALK_SPEED = STRIDE_M / CYCLE_S


def foot_forward(phase, cycle_index):
    """World forward position of an ankle: fixed in stance, eased forward one stride in swing."""
    if phase < STANCE:
        return cycle_index * STRIDE_M
    return cycle_index * STRIDE_M + STRIDE_M * smoothstep((phase - STANCE) / (1.0 - STANCE))


def walk_frame(t):
    """Local rotations (degrees, per joint: x, z, y) and the root position (metres) at time t."""
    rot = {}
    # Centred so each stance foot passes from 0.31 strides ahead of the hips to 0.31 behind;
    # the hips are lowest in double support (phase 0 and 0.5), as in a real gait.
    hips_forward = WALK_SPEED * t - 0.5 * STANCE * STRIDE_M
    hips_height = HIP_HEIGHT - 0.07 - 0.012 * math.cos(4 * math.pi * t / CYCLE_S)
    for side, phase_offset in (("Left", 0.0), ("Right", 0.5)):
        cycle = t / CYCLE_S + phase_offset
        phase = cycle % 1.0
        ankle_forward = foot_forward(phase, math.floor(cycle)) - phase_offset * STRIDE_M
        lift = 0.07 * math.sin(math.pi * (phase - STANCE) / (1 - STANCE)) if phase >= STANCE else 0.0
        down = hips_height - 0.05 - (ANKLE_HEIGHT + lift)
        thigh, knee = leg_ik(ankle_forward - hips_forward, down)
        toe_roll = 25.0 * math.sin(math.pi * (phase - STANCE) / (1 - STANCE)) if phase >= STANCE else 0.0
        # Rotation about +X by -a swings a hanging limb forward by a.
        rot[f"{side}UpLeg"] = (-math.degrees(thigh), 0.0, 0.0)
        rot[f"{side}Leg"] = (math.degrees(knee), 0.0, 0.0)
        rot[f"{side}Foot"] = (math.degrees(thigh) - math.degrees(knee), 0.0, 0.0)
        rot[f"{side}ToeBase"] = (-toe_roll, 0.0, 0.0)
        # Arms hang (about Z) and swing opposite to the leg of their side (about X).
        sign = 1.0 if side == "Left" else -1.0
        swing = 18.0 * math.sin(2 * math.pi * (cycle + 0.25))
        rot[f"{side}Arm"] = (-swing, -78.0 * sign, 0.0)
        rot[f"{side}ForeArm"] = (0.0, 0.0, -(15.0 + 8.0 * math.sin(2 * math.pi * (cycle + 0.25))) * sign)
    rot["Spine"] = (3.0, 0.0, 6.0 * math.sin(2 * math.pi * t / CYCLE_S))
    rot["Chest"] = (2.0, 0.0, -4.0 * math.sin(2 * math.pi * t / CYCLE_S))
    rot["Head"] = (-3.0, 0.0, 0.0)
    return rot, (0.0, hips_height, hips_forward)


def write_walk_bvh(path):
    order, parents, offsets, children = ordered_skeleton()
    lines = ["HIERARCHY"]

    def emit(name, depth):
        pad = "  " * depth
        offset = offsets[name]
        if name.endswith("_end"):
            lines.append(f"{pad}End Site")
        else:
            lines.append(f"{pad}{'ROOT' if parents[name] is None else 'JOINT'} {name}")
        lines.append(f"{pad}{{")
        cm = [0.0, 0.0, 0.0] if parents[name] is None else [100.0 * v for v in offset]
        lines.append(f"{pad}  OFFSET {cm[0]:.4f} {cm[1]:.4f} {cm[2]:.4f}")
        if not name.endswith("_end"):
            position = "Xposition Yposition Zposition " if parents[name] is None else ""
            count = 6 if parents[name] is None else 3
            lines.append(f"{pad}  CHANNELS {count} {position}Xrotation Zrotation Yrotation")
            for child in children.get(name, []):
                emit(child, depth + 1)
        lines.append(f"{pad}}}")

    emit("Hips", 0)
    frames = int(round(2 * CYCLE_S * FPS)) + 1
    lines += ["MOTION", f"Frames: {frames}", f"Frame Time: {1.0 / FPS:.7f}"]
    animated = [name for name in order if not name.endswith("_end")]
    for k in range(frames):
        rot, root = walk_frame(k / FPS)
        values = [100.0 * root[0], 100.0 * root[1], 100.0 * root[2]]
        for name in animated:
            values += rot.get(name, (0.0, 0.0, 0.0))
        lines.append(" ".join(f"{v:.4f}" for v in values))
    path.write_text("\n".join(lines) + "\n")


# --- the wave (glTF) ------------------------------------------------------------------------
BLENDER_NAMES = {
    "Hips": "hips", "Spine": "spine", "Chest": "chest", "Neck": "neck", "Head": "head",
    "Shoulder": "shoulder", "Arm": "upper_arm", "ForeArm": "forearm", "Hand": "hand",
    "UpLeg": "thigh", "Leg": "shin", "Foot": "foot", "ToeBase": "toe",
}


def blender_name(name):
    for side, suffix in (("Left", ".L"), ("Right", ".R")):
        if name.startswith(side):
            return BLENDER_NAMES[name[len(side):]] + suffix
    return BLENDER_NAMES[name]


def quat_from_euler_xzy(x_deg, z_deg, y_deg):
    """Quaternion [x, y, z, w] of Rx * Rz * Ry (the BVH channel order used above)."""
    def axis(ax, deg):
        h = math.radians(deg) / 2
        s = math.sin(h)
        return (s * ax[0], s * ax[1], s * ax[2], math.cos(h))

    def mul(a, b):
        ax, ay, az, aw = a
        bx, by, bz, bw = b
        return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
                aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)

    return mul(mul(axis((1, 0, 0), x_deg), axis((0, 0, 1), z_deg)), axis((0, 1, 0), y_deg))


WAVE_STROKE_S = 0.4


def wave_frame(t):
    """Local rotations (degrees x, z, y) while standing and waving the right hand."""
    rot = {}
    for side in ("Left", "Right"):
        rot[f"{side}UpLeg"] = (-2.0, 0.0, 0.0)
        rot[f"{side}Leg"] = (4.0, 0.0, 0.0)
        rot[f"{side}Foot"] = (-2.0, 0.0, 0.0)
    rot["LeftArm"] = (0.0, -78.0, 0.0)
    raise_in = smoothstep(t / 0.5)
    rot["RightArm"] = (0.0, 78.0 - 98.0 * raise_in, 0.0)
    # Strokes start once the arm is up (t = 0.5 s): forearm upright, swinging +-28 degrees.
    strokes = 0.0 if t < 0.5 else math.sin(math.pi * (t - 0.5) / WAVE_STROKE_S)
    rot["RightForeArm"] = (0.0, -85.0 * raise_in + 28.0 * strokes * raise_in, 0.0)
    rot["Head"] = (0.0, 0.0, -8.0 * raise_in)
    return rot


def box(center_from, center_to, half_width):
    """24 vertices (with normals) and 36 indices of a box spanning two points."""
    a = [center_from[i] for i in range(3)]
    b = [center_to[i] for i in range(3)]
    lo = [min(a[i], b[i]) - half_width for i in range(3)]
    hi = [max(a[i], b[i]) + half_width for i in range(3)]
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (-1, 1):
            u, v = [i for i in range(3) if i != axis]
            base = len(positions)
            for cu, cv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = hi[axis] if sign > 0 else lo[axis]
                p[u] = hi[u] if cu else lo[u]
                p[v] = hi[v] if cv else lo[v]
                positions.append(p)
                n = [0.0, 0.0, 0.0]
                n[axis] = float(sign)
                normals.append(n)
            # The quad 0-1-2-3 runs counter-clockwise about e_u x e_v, which is +x, -y, +z for
            # axis 0, 1, 2; flip it where the face's outward normal points the other way.
            along_uv_normal = (sign > 0) == (axis != 1)
            quad = [0, 1, 2, 0, 2, 3] if along_uv_normal else [0, 2, 1, 0, 3, 2]
            indices += [base + q for q in quad]
    return positions, normals, indices


def write_wave_gltf(path):
    order, parents, offsets, children = ordered_skeleton()
    joints = [name for name in order if not name.endswith("_end")]
    index = {name: i for i, name in enumerate(joints)}
    world = {}
    for name in order:
        parent = parents[name]
        base = world[parent] if parent else (0.0, 0.0, 0.0)
        world[name] = tuple(base[i] + offsets[name][i] for i in range(3))

    # Mesh: a box per bone, rigidly bound to the bone's start joint.
    positions, normals, joint_ids, indices = [], [], [], []
    for name in order:
        parent = parents[name]
        if parent is None:
            continue
        p, n, idx = box(world[parent], world[name], 0.045 if "Leg" in parent or "Spine" in parent else 0.035)
        base = len(positions)
        positions += p
        normals += n
        joint_ids += [index[parent]] * len(p)
        indices += [base + i for i in idx]

    frames = int(round(0.5 * FPS + 6 * WAVE_STROKE_S * FPS)) + 1
    times = [k / FPS for k in range(frames)]
    rotations = {name: [] for name in joints}
    for t in times:
        rot = wave_frame(t)
        for name in joints:
            rotations[name].append(quat_from_euler_xzy(*rot.get(name, (0.0, 0.0, 0.0))))
    animated = [name for name in joints if name in wave_frame(0.0)]

    blob = bytearray()
    views, accessors = [], []

    def add(data_bytes, target=None):
        while len(blob) % 4:
            blob.append(0)
        view = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data_bytes)}
        if target:
            view["target"] = target
        blob.extend(data_bytes)
        views.append(view)
        return len(views) - 1

    def accessor(view, component, count, kind, **extra):
        accessors.append({"bufferView": view, "componentType": component, "count": count,
                          "type": kind, **extra})
        return len(accessors) - 1

    flat = lambda rows: [v for row in rows for v in row]  # noqa: E731
    pos = accessor(add(struct.pack(f"<{3 * len(positions)}f", *flat(positions)), 34962), 5126,
                   len(positions), "VEC3",
                   min=[min(p[i] for p in positions) for i in range(3)],
                   max=[max(p[i] for p in positions) for i in range(3)])
    nrm = accessor(add(struct.pack(f"<{3 * len(normals)}f", *flat(normals)), 34962), 5126,
                   len(normals), "VEC3")
    jnt = accessor(add(struct.pack(f"<{4 * len(joint_ids)}B", *flat([[j, 0, 0, 0] for j in joint_ids])), 34962),
                   5121, len(joint_ids), "VEC4")
    wgt = accessor(add(struct.pack(f"<{4 * len(joint_ids)}f", *flat([[1.0, 0, 0, 0]] * len(joint_ids))), 34962),
                   5126, len(joint_ids), "VEC4")
    ind = accessor(add(struct.pack(f"<{len(indices)}H", *indices), 34963), 5123, len(indices), "SCALAR")
    inverse_bind = []
    for name in joints:
        x, y, z = world[name]
        inverse_bind += [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -x, -y, -z, 1]
    ibm = accessor(add(struct.pack(f"<{len(inverse_bind)}f", *inverse_bind)), 5126, len(joints), "MAT4")
    time_acc = accessor(add(struct.pack(f"<{len(times)}f", *times)), 5126, len(times), "SCALAR",
                        min=[times[0]], max=[times[-1]])
    channels, samplers = [], []
    for name in animated:
        out = accessor(add(struct.pack(f"<{4 * len(times)}f", *flat(rotations[name]))), 5126,
                       len(times), "VEC4")
        samplers.append({"input": time_acc, "output": out, "interpolation": "LINEAR"})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": index[name], "path": "rotation"}})

    nodes = []
    for name in joints:
        node = {"name": blender_name(name), "translation": list(offsets[name])}
        kids = [index[c] for c in children.get(name, []) if c in index]
        if kids:
            node["children"] = kids
        nodes.append(node)
    nodes.append({"name": "body", "mesh": 0, "skin": 0})
    document = {
        "asset": {"version": "2.0", "generator": "emotionize scripts/generate-samples.py"},
        "scene": 0,
        "scenes": [{"name": "wave", "nodes": [index["Hips"], len(nodes) - 1]}],
        "nodes": nodes,
        "meshes": [{"name": "body", "primitives": [{
            "attributes": {"POSITION": pos, "NORMAL": nrm, "JOINTS_0": jnt, "WEIGHTS_0": wgt},
            "indices": ind, "material": 0}]}],
        "materials": [{"name": "clay", "pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.55, 0.4, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.8}}],
        "skins": [{"name": "rig", "joints": list(range(len(joints))), "skeleton": index["Hips"],
                   "inverseBindMatrices": ibm}],
        "animations": [{"name": "wave", "channels": channels, "samplers": samplers}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }
    path.write_text(json.dumps(document, indent=1) + "\n")


def main():
    samples = ROOT / "samples"
    samples.mkdir(exist_ok=True)
    write_walk_bvh(samples / "walk.bvh")
    write_wave_gltf(samples / "wave.gltf")
    print(f"wrote {samples / 'walk.bvh'} and {samples / 'wave.gltf'}")


if __name__ == "__main__":
    main()
