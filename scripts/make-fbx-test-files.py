"""Writes the FBX and Collada files the FBX reader tests use into tests/data/fbx.

The project's own samples go through writers other than Assimp (the library that reads them):

- Blender's FBX exporter (binary FBX 7.4), run on samples/walk.bvh and samples/wave.gltf, in
  metres Y-up and centimetres Z-up (Blender writes no ASCII FBX), and its Collada exporter
  (metres, Z-up: it declares Z_UP whatever its axis options do to the data, so a "Y-up" export
  would be mislabelled);
- ascii_walk.fbx: an ASCII FBX 7.4 file written by this script itself from samples/walk.bvh
  (no other ASCII FBX writer but Assimp's is available here), centimetres, Y-up;
- mixamo_walk.fbx: the same under Mixamo's joint names ("mixamorig:Hips", "mixamorig:Spine1",
  "mixamorig:HeadTop_End", ...), for the name presets;
- broken/: one defect each (truncated, wrong magic, a node claiming a huge property count,
  FBX 6.1, no skeleton), for the error-message tests.

Run from the checkout:
  blender --background --factory-startup --python scripts/make-fbx-test-files.py
Without Blender (python3 scripts/make-fbx-test-files.py) only the ASCII and broken files are
written. With "-- --bench OUT.fbx" it writes only the benchmark's Mixamo-sized character
instead (a 16k-vertex body skinned to a 65-joint humanoid, 2 s at 30 fps; not committed).
"""

import builtins
import math
import pathlib
import struct
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "tests" / "data" / "fbx"
SAMPLES = ROOT / "samples"

try:
    import bpy  # only inside Blender
except ImportError:
    bpy = None


# --- BVH parsing (samples/walk.bvh, for the ASCII FBX) ------------------------------------------


def read_bvh(path):
    """Joints (name, parent, offset, channels) and frames (lists of floats) of a BVH file."""
    tokens = path.read_text().split()
    joints, stack, i = [], [], 0
    while tokens[i] != "MOTION":
        word = tokens[i]
        if word in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1})
            i += 2
        elif word == "End":
            joints.append({"name": joints[stack[-1]]["name"] + "_end", "parent": stack[-1]})
            i += 2
        elif word == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif word == "}":
            stack.pop()
            i += 1
        elif word == "OFFSET":
            joints[stack[-1]]["offset"] = [float(v) for v in tokens[i + 1 : i + 4]]
            i += 4
        elif word == "CHANNELS":
            count = int(tokens[i + 1])
            joints[stack[-1]]["channels"] = tokens[i + 2 : i + 2 + count]
            i += 2 + count
        else:
            i += 1
    frames = int(tokens[i + 2])
    frame_time = float(tokens[i + 5])
    values = [float(v) for v in tokens[i + 6 :]]
    width = sum(len(j.get("channels", [])) for j in joints)
    return joints, [values[k * width : (k + 1) * width] for k in range(frames)], frame_time


def matrix_from_axis(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "X":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "Y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(3)) for c in range(3)] for r in range(3)]


def euler_xyz_degrees(m):
    """FBX's default rotation order eEulerXYZ: M = Rz * Ry * Rx; returns (x, y, z) degrees."""
    y = math.asin(max(-1.0, min(1.0, -m[2][0])))
    if abs(m[2][0]) < 0.999999:
        x = math.atan2(m[2][1], m[2][2])
        z = math.atan2(m[1][0], m[0][0])
    else:
        x = math.atan2(-m[1][2], m[1][1])
        z = 0.0
    return [math.degrees(x), math.degrees(y), math.degrees(z)]


# --- ASCII FBX 7.4 ------------------------------------------------------------------------------

KTIME_PER_SECOND = 46186158000


def fbx_numbers(values, per_line=12):
    text = [",".join(f"{v:.9g}" if isinstance(v, float) else str(v) for v in values[i : i + per_line])
            for i in range(0, len(values), per_line)]
    return ",\n\t\t\t\t".join(text)


def add_animation(objects, connections, ids, model_id, joints, tracks, times):
    """One stack "walk" with a base layer and a T and R curve node per joint."""
    stack, layer = next(ids), next(ids)
    stop = times[-1]
    objects.append(
        f'\tAnimationStack: {stack}, "AnimStack::walk", "" {{\n\t\tProperties70:  {{\n'
        f'\t\t\tP: "LocalStop", "KTime", "Time", "",{stop}\n'
        f'\t\t\tP: "ReferenceStop", "KTime", "Time", "",{stop}\n\t\t}}\n\t}}\n')
    objects.append(f'\tAnimationLayer: {layer}, "AnimLayer::BaseLayer", "" {{\n\t}}\n')
    connections.append(f'\tC: "OO",{layer},{stack}\n')
    key_times = fbx_numbers(times)
    for j, joint in enumerate(joints):
        for kind, prop, values in (("T", "Lcl Translation", tracks[j]["t"]),
                                   ("R", "Lcl Rotation", tracks[j]["r"])):
            node = next(ids)
            objects.append(
                f'\tAnimationCurveNode: {node}, "AnimCurveNode::{kind}", "" {{\n\t\tProperties70:  {{\n'
                + "".join(f'\t\t\tP: "d|{axis}", "Number", "", "A",{values[0][a]:.9g}\n'
                          for a, axis in enumerate("XYZ"))
                + "\t\t}\n\t}\n")
            connections.append(f'\tC: "OO",{node},{layer}\n')
            connections.append(f'\tC: "OP",{node},{model_id[j]}, "{prop}"\n')
            for a, axis in enumerate("XYZ"):
                curve = next(ids)
                n = len(times)
                objects.append(
                    f'\tAnimationCurve: {curve}, "AnimCurve::", "" {{\n\t\tDefault: 0\n'
                    "\t\tKeyVer: 4009\n"
                    f"\t\tKeyTime: *{n} {{\n\t\t\ta: {key_times}\n\t\t}}\n"
                    f"\t\tKeyValueFloat: *{n} {{\n\t\t\ta: {fbx_numbers([float(v[a]) for v in values])}\n\t\t}}\n"
                    "\t\tKeyAttrFlags: *1 {\n\t\t\ta: 8456\n\t\t}\n"
                    "\t\tKeyAttrDataFloat: *4 {\n\t\t\ta: 0,0,218434821,0\n\t\t}\n"
                    f"\t\tKeyAttrRefCount: *1 {{\n\t\t\ta: {n}\n\t\t}}\n\t}}\n")
                connections.append(f'\tC: "OP",{curve},{node}, "d|{axis}"\n')


# Mixamo's names for samples/walk.bvh's joints where they differ (Mixamo's rigs have Spine1 for
# the chest and "_End" tips); every name gets the "mixamorig:" namespace.
MIXAMO_NAMES = {"Chest": "Spine1", "Head_end": "HeadTop_End", "LeftToeBase_end": "LeftToe_End",
                "RightToeBase_end": "RightToe_End", "LeftHand_end": "LeftHandMiddle1",
                "RightHand_end": "RightHandMiddle1"}


def mixamo_name(name):
    return "mixamorig:" + MIXAMO_NAMES.get(name, name)


def write_ascii_walk(path, animated=True, rename=lambda name: name):
    """samples/walk.bvh as ASCII FBX 7.4, each joint called rename(its BVH name)."""
    joints, frames, frame_time = read_bvh(SAMPLES / "walk.bvh")
    for joint in joints:
        joint["name"] = rename(joint["name"])
    fps = round(1.0 / frame_time)
    # Per joint and frame: translation (cm) and XYZ Euler angles (degrees).
    tracks = []
    for j, joint in enumerate(joints):
        tracks.append({"t": [], "r": []})
    for frame in frames:
        cursor = 0
        for joint, track in zip(joints, tracks):
            translation = list(joint["offset"])
            rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
            for channel in joint.get("channels", []):
                value = frame[cursor]
                cursor += 1
                if channel.endswith("position"):
                    translation["XYZ".index(channel[0])] = value
                else:
                    rotation = matmul(rotation, matrix_from_axis(channel[0], value))
            track["t"].append(translation)
            track["r"].append(euler_xyz_degrees(rotation))
    times = [round(k * KTIME_PER_SECOND / fps) for k in range(len(frames))]

    ids = iter(range(1000000, 10000000))
    objects, connections = [], []
    model_id = []
    for j, joint in enumerate(joints):
        uid = next(ids)
        model_id.append(uid)
        # The node's own transform is the BVH rest pose (offset, no rotation), as in the BVH.
        t0, r0 = joint["offset"], [0.0, 0.0, 0.0]
        objects.append(
            f'\tModel: {uid}, "Model::{joint["name"]}", "LimbNode" {{\n'
            "\t\tVersion: 232\n\t\tProperties70:  {\n"
            f'\t\t\tP: "Lcl Translation", "Lcl Translation", "", "A",{t0[0]:.9g},{t0[1]:.9g},{t0[2]:.9g}\n'
            f'\t\t\tP: "Lcl Rotation", "Lcl Rotation", "", "A",{r0[0]:.9g},{r0[1]:.9g},{r0[2]:.9g}\n'
            "\t\t}\n\t\tShading: Y\n\t\tCulling: \"CullingOff\"\n\t}\n")
        parent = 0 if joint["parent"] < 0 else model_id[joint["parent"]]
        connections.append(f'\tC: "OO",{uid},{parent}\n')
    stop = times[-1]
    if animated:
        add_animation(objects, connections, ids, model_id, joints, tracks, times)
    header = (
        "; FBX 7.4.0 project file\n"
        "; Written by scripts/make-fbx-test-files.py from samples/walk.bvh\n"
        "; ----------------------------------------------------\n\n"
        "FBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n"
        '\tCreator: "emotionize make-fbx-test-files.py"\n}\n'
        "GlobalSettings:  {\n\tVersion: 1000\n\tProperties70:  {\n"
        '\t\tP: "UpAxis", "int", "Integer", "",1\n'
        '\t\tP: "UpAxisSign", "int", "Integer", "",1\n'
        '\t\tP: "FrontAxis", "int", "Integer", "",2\n'
        '\t\tP: "FrontAxisSign", "int", "Integer", "",1\n'
        '\t\tP: "CoordAxis", "int", "Integer", "",0\n'
        '\t\tP: "CoordAxisSign", "int", "Integer", "",1\n'
        '\t\tP: "UnitScaleFactor", "double", "Number", "",1\n'
        '\t\tP: "TimeMode", "enum", "", "",6\n'
        f'\t\tP: "TimeSpanStop", "KTime", "Time", "",{stop}\n'
        "\t}\n}\n")
    text = (header + "Objects:  {\n" + "".join(objects) + "}\n" + "Connections:  {\n" +
            "".join(connections) + "}\n")
    path.write_text(text)


# --- broken files -------------------------------------------------------------------------------

BINARY_MAGIC = b"Kaydara FBX Binary  \x00\x1a\x00"


def binary_node(name, properties=b"", property_count=0, children=b"", offset=27,
                claimed_count=None):
    """One FBX 7.4 node record (32-bit offsets) starting at byte `offset`."""
    nested = children + (b"\x00" * 13 if children else b"")
    header_size = 13 + len(name)
    end = offset + header_size + len(properties) + len(nested)
    count = property_count if claimed_count is None else claimed_count
    return struct.pack("<IIIB", end, count, len(properties), len(name)) + name + properties + nested


def write_broken(folder):
    folder.mkdir(parents=True, exist_ok=True)
    good = (OUT / "walk_m_yup.fbx").read_bytes() if (OUT / "walk_m_yup.fbx").exists() else None
    if good is not None:  # cut inside the first node records
        (folder / "truncated.fbx").write_bytes(good[:2000])
    version = struct.pack("<I", 7400)
    prop = b"I" + struct.pack("<i", 1003)
    header = BINARY_MAGIC + version
    (folder / "wrong_magic.fbx").write_bytes(b"Kaydara FBX Binory  \x00\x1a\x00" + version +
                                             binary_node(b"FBXHeaderExtension", prop, 1))
    (folder / "huge_property_count.fbx").write_bytes(
        header + binary_node(b"FBXHeaderExtension", prop, 1, claimed_count=0xFFFFFFF0) +
        b"\x00" * 13)
    (folder / "fbx61.fbx").write_bytes(BINARY_MAGIC + struct.pack("<I", 6100) +
                                       binary_node(b"FBXHeaderExtension", prop, 1) + b"\x00" * 13)
    ascii_text = (OUT / "ascii_walk.fbx").read_text()
    # Only the header and global settings: a valid file with nothing in it.
    (folder / "no_skeleton.fbx").write_text(ascii_text[: ascii_text.index("Objects:")] +
                                            "Objects:  {\n}\nConnections:  {\n}\n")
    write_ascii_walk(folder / "no_animation.fbx", animated=False)


# --- Blender exports ----------------------------------------------------------------------------


def reset_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def import_walk():
    # Blender 3.4's BVH importer opens with mode 'rU', which Python 3.11 no longer accepts.
    real_open = builtins.open

    def open_without_u(file, mode="r", *args, **kwargs):
        return real_open(file, mode.replace("U", ""), *args, **kwargs)

    builtins.open = open_without_u
    try:
        bpy.ops.import_anim.bvh(filepath=str(SAMPLES / "walk.bvh"), global_scale=0.01,
                                frame_start=0, use_fps_scale=False, update_scene_fps=True,
                                update_scene_duration=True, rotate_mode="NATIVE",
                                axis_forward="-Z", axis_up="Y")
    finally:
        builtins.open = real_open
    # Blender 3.4 keys the BVH's first frame at frame_start + 1 and only ever lengthens the
    # scene: move the keys to start at frame 0 (time 0, as in the BVH) and bake exactly them.
    for obj in bpy.context.scene.objects:
        if obj.animation_data and obj.animation_data.action:
            for curve in obj.animation_data.action.fcurves:
                for key in curve.keyframe_points:
                    key.co.x -= 1
                    key.handle_left.x -= 1
                    key.handle_right.x -= 1
    _, frames, frame_time = read_bvh(SAMPLES / "walk.bvh")
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = round(1 / frame_time), 1.0
    scene.frame_start, scene.frame_end = 0, len(frames) - 1


def import_wave():
    import numpy  # Blender 3.4's glTF importer still uses numpy.bool
    numpy.bool = bool
    scene = bpy.context.scene
    scene.render.fps = 30
    scene.render.fps_base = 1.0
    bpy.ops.import_scene.gltf(filepath=str(SAMPLES / "wave.gltf"))
    scene.frame_start = 0
    scene.frame_end = 87


AXES = {"yup": ("Y", "-Z"), "zup": ("Z", "Y")}


def export_fbx(path, axes, centimetres, leaf_bones=False):
    up, forward = AXES[axes]
    # FBX_SCALE_NONE writes centimetre values with UnitScaleFactor 1; FBX_SCALE_UNITS writes
    # metre values with UnitScaleFactor 100.
    bpy.ops.export_scene.fbx(filepath=str(path), axis_up=up, axis_forward=forward,
                             apply_unit_scale=True,
                             apply_scale_options="FBX_SCALE_NONE" if centimetres else
                             "FBX_SCALE_UNITS",
                             object_types={"ARMATURE", "MESH"}, use_armature_deform_only=False,
                             add_leaf_bones=leaf_bones, bake_anim=True, bake_anim_use_all_bones=True,
                             bake_anim_use_nla_strips=False, bake_anim_use_all_actions=False,
                             bake_anim_force_startend_keying=True, bake_anim_step=1.0,
                             bake_anim_simplify_factor=0.0, path_mode="STRIP")


def key_every_bone():
    """Collada's exporter writes only bones with keys (and the rest pose, not the current pose,
    for the others): key every bone's pose at every frame first. A bone whose keys never change
    still comes out in its rest pose (the walk's head, the wave's still limbs)."""
    scene = bpy.context.scene
    rig = next(obj for obj in scene.objects if obj.type == "ARMATURE")
    bpy.context.view_layer.objects.active = rig
    rig.select_set(True)
    bpy.ops.object.mode_set(mode="POSE")
    for frame in range(scene.frame_start, scene.frame_end + 1):
        scene.frame_set(frame)
        for bone in rig.pose.bones:
            bone.keyframe_insert("location", frame=frame)
            bone.keyframe_insert("rotation_quaternion" if bone.rotation_mode == "QUATERNION"
                                 else "rotation_euler", frame=frame)
            bone.keyframe_insert("scale", frame=frame)
    bpy.ops.object.mode_set(mode="OBJECT")


def export_dae(path):
    key_every_bone()
    bpy.ops.wm.collada_export(filepath=str(path), include_armatures=True,
                              deform_bones_only=False, include_animations=True, sampling_rate=1,
                              keep_smooth_curves=False, keep_keyframes=False,
                              export_animation_type_selection="sample",
                              limit_precision=False)


def write_png(path, size=4):
    """A small checkerboard PNG, written here (RGB, 8 bits, no filter)."""
    import zlib

    rows = b"".join(b"\x00" + b"".join(bytes((200, 120, 80) if (x + y) % 2 else (90, 60, 40))
                                          for x in range(size)) for y in range(size))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    path.write_bytes(b"\x89PNG\r\n\x1a\n" +
                     chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)) +
                     chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def export_textured_wave(path):
    """The wave with a base-colour texture on its material, embedded in the FBX."""
    reset_scene()
    import_wave()
    texture = path.with_suffix(".png")
    write_png(texture)
    material = bpy.data.materials["clay"]
    nodes = material.node_tree.nodes
    image = nodes.new("ShaderNodeTexImage")
    image.image = bpy.data.images.load(str(texture))
    shader = next(node for node in nodes if node.type == "BSDF_PRINCIPLED")
    material.node_tree.links.new(image.outputs["Color"], shader.inputs["Base Color"])
    body = next(obj for obj in bpy.context.scene.objects if obj.type == "MESH")
    body.data.uv_layers.new(name="UVMap")  # the wave has none; a texture needs coordinates
    bpy.ops.export_scene.fbx(filepath=str(path), axis_up="Y", axis_forward="-Z",
                             apply_scale_options="FBX_SCALE_UNITS",
                             object_types={"ARMATURE", "MESH"}, add_leaf_bones=False,
                             bake_anim=True, bake_anim_simplify_factor=0.0,
                             bake_anim_use_nla_strips=False, bake_anim_use_all_actions=False,
                             path_mode="COPY", embed_textures=True)
    texture.unlink()


def blender_exports():
    export_textured_wave(OUT / "wave_textured.fbx")
    for sample, load in (("walk", import_walk), ("wave", import_wave)):
        for name, axes, centimetres in ((f"{sample}_m_yup", "yup", False),
                                        (f"{sample}_cm_zup", "zup", True)):
            reset_scene()
            load()
            # Leaf bones ("Head_end", ...) stand for the BVH's End Sites, which the BVH reader
            # keeps as joints of the same names.
            export_fbx(OUT / f"{name}.fbx", axes, centimetres, leaf_bones=sample == "walk")
        reset_scene()
        load()
        export_dae(OUT / f"{sample}_m_zup.dae")


# --- the benchmark's Mixamo-sized character ------------------------------------------------------

FINGERS = ("Thumb", "Index", "Middle", "Ring", "Pinky")


def mixamo_bones():
    """(name, parent, head, tail) of a 65-joint Mixamo-style rig in metres, Z-up, T-pose."""
    bones = [("Hips", None, (0, 0, 1.0), (0, 0, 1.1))]
    chain = [("Spine", 1.1), ("Spine1", 1.22), ("Spine2", 1.34), ("Neck", 1.48), ("Head", 1.56),
             ("HeadTop_End", 1.76)]
    parent = "Hips"
    for (name, z), nxt in zip(chain, chain[1:] + [(None, 1.8)]):
        bones.append((name, parent, (0, 0, z), (0, 0, nxt[1])))
        parent = name
    for side, sx in (("Left", 1), ("Right", -1)):
        arm = [("Shoulder", 0.05, 0.18), ("Arm", 0.18, 0.45), ("ForeArm", 0.45, 0.7),
               ("Hand", 0.7, 0.78)]
        parent = "Spine2"
        for name, x0, x1 in arm:
            bones.append((side + name, parent, (sx * x0, 0, 1.42), (sx * x1, 0, 1.42)))
            parent = side + name
        for f, finger in enumerate(FINGERS):
            y = -0.04 + 0.02 * f
            parent = side + "Hand"
            for k in range(4):
                name = f"{side}Hand{finger}{k + 1}" if k < 3 else f"{side}Hand{finger}4"
                x0 = 0.78 + 0.025 * k
                bones.append((name, parent, (sx * x0, y, 1.42), (sx * (x0 + 0.025), y, 1.42)))
                parent = name
        leg = [("UpLeg", (0.1, 0, 0.95), (0.1, 0, 0.52)), ("Leg", (0.1, 0, 0.52), (0.1, 0, 0.08)),
               ("Foot", (0.1, 0, 0.08), (0.1, -0.12, 0.02)),
               ("ToeBase", (0.1, -0.12, 0.02), (0.1, -0.2, 0.02)),
               ("Toe_End", (0.1, -0.2, 0.02), (0.1, -0.25, 0.02))]
        parent = "Hips"
        for name, head, tail in leg:
            bones.append((side + name, parent, (sx * head[0], head[1], head[2]),
                          (sx * tail[0], tail[1], tail[2])))
            parent = side + name
    return bones


def write_bench_character(path):
    import bmesh
    from mathutils import Vector

    reset_scene()
    scene = bpy.context.scene
    scene.render.fps = 30
    scene.frame_start, scene.frame_end = 0, 60
    armature = bpy.data.armatures.new("Armature")
    rig = bpy.data.objects.new("Armature", armature)
    scene.collection.objects.link(rig)
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="EDIT")
    bones = mixamo_bones()
    assert len(bones) == 65, len(bones)
    for name, parent, head, tail in bones:
        bone = armature.edit_bones.new("mixamorig:" + name)
        bone.head, bone.tail = head, tail
        if parent:
            bone.parent = armature.edit_bones["mixamorig:" + parent]
    bpy.ops.object.mode_set(mode="OBJECT")

    # A 16 x 16 tube around every bone, weighted to it and blended into its parent at the root.
    mesh = bpy.data.meshes.new("Body")
    body = bpy.data.objects.new("Body", mesh)
    scene.collection.objects.link(body)
    bm = bmesh.new()
    weights = []  # per vertex: [(bone, weight)]
    for name, parent, head, tail in bones:
        head, tail = Vector(head), Vector(tail)
        axis = tail - head
        radius = max(0.008, min(0.07, 0.25 * axis.length))
        side = axis.orthogonal().normalized()
        other = axis.normalized().cross(side)
        rings = []
        for r in range(16):
            s = r / 15
            ring = []
            for k in range(16):
                a = 2 * math.pi * k / 16
                ring.append(bm.verts.new(head + axis * s + radius * (math.cos(a) * side +
                                                                     math.sin(a) * other)))
                blend = 0.5 * (1 - s / 0.3) if parent and s < 0.3 else 0.0
                weights.append([("mixamorig:" + name, 1 - blend)] +
                               ([("mixamorig:" + parent, blend)] if blend > 0 else []))
            rings.append(ring)
        for r in range(15):
            for k in range(16):
                bm.faces.new((rings[r][k], rings[r][(k + 1) % 16], rings[r + 1][(k + 1) % 16],
                              rings[r + 1][k]))
    for face in bm.faces:
        face.smooth = True  # one normal per vertex, as on a character's skin
    bm.to_mesh(mesh)
    bm.free()
    material = bpy.data.materials.new("Skin")
    material.diffuse_color = (0.8, 0.6, 0.5, 1.0)
    mesh.materials.append(material)
    for name, _, _, _ in bones:
        body.vertex_groups.new(name="mixamorig:" + name)
    for v, influences in enumerate(weights):
        for bone, weight in influences:
            body.vertex_groups[bone].add([v], weight, "REPLACE")
    body.parent = rig
    body.modifiers.new("Armature", "ARMATURE").object = rig

    # Two seconds of a swinging walk-like motion on every bone.
    bpy.context.view_layer.objects.active = rig
    bpy.ops.object.mode_set(mode="POSE")
    for frame in range(61):
        t = frame / 30
        for b, pose_bone in enumerate(rig.pose.bones):
            pose_bone.rotation_mode = "XYZ"
            pose_bone.rotation_euler = (0.3 * math.sin(2 * math.pi * t + b), 0.1 * math.sin(
                4 * math.pi * t + 2 * b), 0.05 * math.cos(2 * math.pi * t + b))
            pose_bone.keyframe_insert("rotation_euler", frame=frame)
        hips = rig.pose.bones["mixamorig:Hips"]
        hips.location = (0, 0.6 * t, 0.02 * math.sin(4 * math.pi * t))
        hips.keyframe_insert("location", frame=frame)
    bpy.ops.object.mode_set(mode="OBJECT")
    export_fbx(path, "yup", centimetres=True)


def main():
    arguments = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else []
    if arguments[:1] == ["--bench"]:
        write_bench_character(pathlib.Path(arguments[1]))
        return
    OUT.mkdir(parents=True, exist_ok=True)
    if bpy is not None:
        blender_exports()
    write_ascii_walk(OUT / "ascii_walk.fbx")
    write_ascii_walk(OUT / "mixamo_walk.fbx", rename=mixamo_name)
    write_broken(OUT / "broken")


if __name__ == "__main__":
    main()
