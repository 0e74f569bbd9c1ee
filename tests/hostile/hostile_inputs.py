#!/usr/bin/env python3
"""Hostile inputs and hostile environments (issue 16): generates the inputs of one class of
cases into a fresh scratch folder, runs the emotionize executable on each, and checks what
must hold for every case: the exit code, the exact message, no crash (no signal, no sanitizer
report), nothing left in the output folder, and every input and configuration file
byte-identical afterwards.

    hostile_inputs.py BINARY SOURCE_DIR CLASS

CLASS is one of: numbers, exceptions, nesting, files, overwrite, environment, task_limit,
sigkill, gltf_rules. Nothing here is committed as data: every input is made by this script
(from samples/, which scripts/generate-samples.py authored, or from scratch).
"""

import base64
import ctypes
import hashlib
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

BINARY, SOURCE, CLASS = sys.argv[1], sys.argv[2], sys.argv[3]
SAMPLES = os.path.join(SOURCE, "samples")
SANITIZER_MARKS = ("ERROR: AddressSanitizer", "runtime error:", "ERROR: LeakSanitizer")
failures = []


def fail(case, text):
    failures.append(f"{case}: {text}")
    print(f"FAIL {case}: {text}", file=sys.stderr)


def snapshot(folder):
    """Relative path -> sha256 of every regular file below folder (hidden ones too)."""
    out = {}
    for root, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(root, name)
            if os.path.isfile(path) and not os.path.islink(path):
                with open(path, "rb") as f:
                    out[os.path.relpath(path, folder)] = hashlib.sha256(f.read()).hexdigest()
    return out


def run(argv, cwd, timeout=60, stdin=subprocess.DEVNULL, env=None, shell=False, pre=None):
    try:
        p = subprocess.run(argv, cwd=cwd, stdin=stdin, capture_output=True, timeout=timeout,
                           env=env, shell=shell, preexec_fn=pre)
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {timeout} s"
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def check(case, argv, cwd, code, message, new_files=(), timeout=60, stdin=subprocess.DEVNULL,
          env=None):
    """Runs one case; `message` must appear in standard error exactly; only `new_files` (relative
    to cwd) may appear; every file present before must be unchanged."""
    before = snapshot(cwd)
    rc, out, err = run([BINARY] + argv, cwd, timeout, stdin, env)
    after = snapshot(cwd)
    if rc is None:
        fail(case, err)
        return err
    if rc < 0:
        fail(case, f"killed by signal {-rc}; stderr: {err[-400:]}")
    elif rc != code:
        fail(case, f"exit code {rc}, expected {code}; stderr: {err[-400:]}")
    if message and message not in err:
        fail(case, f"expected the message\n  {message}\nin standard error:\n  {err[-600:]}")
    for mark in SANITIZER_MARKS:
        if mark in err:
            fail(case, f"sanitizer report: {err[-800:]}")
    for name, digest in before.items():
        if after.get(name) != digest:
            fail(case, f"{name} was changed or removed")
    extra = sorted(set(after) - set(before) - set(new_files))
    if extra:
        fail(case, f"files left behind: {extra}")
    print(f"ok   {case}")
    return err


SCRATCH = []


def scratch():
    folder = tempfile.mkdtemp(prefix=f"emotionize-hostile-{CLASS}-")
    os.chmod(folder, 0o777)  # the task limit case runs the tool as another user
    SCRATCH.append(folder)
    return folder


def copy_sample(name, folder, as_name=None):
    target = os.path.join(folder, as_name or name)
    shutil.copyfile(os.path.join(SAMPLES, name), target)
    os.chmod(target, 0o644)
    return target


def write(folder, name, data):
    path = os.path.join(folder, name)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
    os.chmod(path, 0o644)
    return path


def walk_text():
    with open(os.path.join(SAMPLES, "walk.bvh"), "rb") as f:
        return f.read()


def with_frame_time(value):
    lines = walk_text().split(b"\n")
    return b"\n".join(b"Frame Time: " + value if l.startswith(b"Frame Time:") else l
                      for l in lines)


def deep(levels):
    return "[" * levels + "]" * levels


def tiny_gltf(times=(0.0, 0.5, 1.0), extras=None, version="2.0", children=None,
              view_offset=0):
    """A two-node document with one rotation animation, data in a data: URI."""
    data = struct.pack(f"<{len(times)}f", *times)
    data += struct.pack(f"<{4 * len(times)}f", *([0.0, 0.0, 0.0, 1.0] * len(times)))
    doc = {
        "asset": {"version": version},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "root", "children": [1] if children is None else children},
                  {"name": "child"}],
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": view_offset, "byteLength": 4 * len(times)},
                        {"buffer": 0, "byteOffset": 4 * len(times),
                         "byteLength": 16 * len(times)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(times),
                       "type": "SCALAR", "min": [min(times)], "max": [max(times)]},
                      {"bufferView": 1, "componentType": 5126, "count": len(times),
                       "type": "VEC4"}],
        "animations": [{"channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}],
                        "samplers": [{"input": 0, "output": 1}]}],
    }
    if extras is not None:
        doc["extras"] = "EXTRAS"
    text = json.dumps(doc)
    return text.replace('"EXTRAS"', extras) if extras is not None else text


def glb(json_text, bin_chunks=(b"",), version=2, trailing=b""):
    def chunk(kind, payload, pad):
        payload += pad * ((4 - len(payload) % 4) % 4)
        return struct.pack("<II", len(payload), kind) + payload
    body = chunk(0x4E4F534A, json_text.encode(), b" ")
    for data in bin_chunks:
        if data:
            body += chunk(0x004E4942, data, b"\0")
    return struct.pack("<4sII", b"glTF", version, 12 + len(body)) + body + trailing


def glb_doc():
    """(json text, bin bytes) of tiny_gltf with its buffer in the BIN chunk."""
    doc = json.loads(tiny_gltf())
    data = base64.b64decode(doc["buffers"][0].pop("uri").split(",", 1)[1])
    return json.dumps(doc), data


# ---------------------------------------------------------------------------------------------

def case_numbers():
    d = scratch()
    for value, shown in ((b"1e-300", "1e-300"), (b"1e-9", "1e-09"), (b"0.00005", "5e-05"),
                         (b"100", "100")):
        name = "walk_" + shown.replace("-", "m").replace(".", "_") + ".bvh"
        write(d, name, with_frame_time(value))
        line = walk_text().split(b"\n").index(next(l for l in walk_text().split(b"\n")
                                                   if l.startswith(b"Frame Time:"))) + 1
        check(f"bvh frame time {shown}", [name, "-o", "out"], d, 2,
              f"{name}:{line}:13: expected a frame time from 0.0001 to 10 s, found {shown}")
    write(d, "huge.json", '{"name": "huge", "speed": {"tempo_factor": 1e400}}')
    copy_sample("walk.bvh", d)
    check("profile 1e400", ["walk.bvh", "--emotion", "./huge.json", "-o", "out"], d, 1,
          "huge.json: invalid JSON: number overflow parsing '1e400'")
    write(d, "map.json", '{"hips": 1e400}')
    check("mapping 1e400", ["walk.bvh", "--map", "map.json", "-o", "out"], d, 1,
          "map.json: invalid JSON: number overflow parsing '1e400'")
    write(d, "actor.json", '{"animations": {"*": {"period_boundaries_s": [1e400]}}}')
    check("character 1e400", ["segment", "walk.bvh", "--character", "actor.json"], d, 1,
          "actor.json: invalid JSON: number overflow parsing '1e400'")
    write(d, "spacing.gltf", tiny_gltf(times=(0.0, 1e-6, 1e6)))
    check("gltf key spacing tiny against span", ["spacing.gltf", "-o", "out"], d, 2,
          "joint-frames, more than the limit of 16777216")


def case_exceptions():
    d = scratch()
    text = walk_text().replace(b"JOINT Neck", b"JOINT Ne\xffck")
    write(d, "latin.bvh", text)
    err = check("segment non-UTF-8 joint name", ["segment", "latin.bvh"], d, 0, "",
                new_files=["latin.report.json"])
    with open(os.path.join(d, "latin.report.json"), "rb") as f:
        if "Ne\ufffdck" not in f.read().decode("utf-8"):
            fail("segment non-UTF-8 joint name", "the report does not show U+FFFD for the byte")
    os.remove(os.path.join(d, "latin.report.json"))
    check("map --write-json non-UTF-8 joint name",
          ["map", "latin.bvh", "--write-json", "rig.json"], d, 2,
          "rig.json: cannot write as JSON, a name is not UTF-8 text")
    check("convert non-UTF-8 joint name", ["latin.bvh", "-o", "out"], d, 2,
          "names must be UTF-8")
    write(d, "latin\xe9.bvh".encode("latin-1").decode("utf-8", "surrogateescape"), walk_text())
    check("segment non-UTF-8 file name",
          ["segment", "latin\xe9.bvh".encode("latin-1").decode("utf-8", "surrogateescape")],
          d, 0, "", new_files=["latin\udce9.report.json"])


def case_nesting():
    d = scratch()
    copy_sample("walk.bvh", d)
    write(d, "deep.gltf", tiny_gltf(extras=deep(100000)))
    check("gltf extras 100000 deep", ["deep.gltf", "-o", "out"], d, 2,
          "deep.gltf: invalid JSON: nesting deeper than 64 levels at line 1, column ")
    for kind, flag in (("profile", "--emotion"), ("map", "--map"), ("character", "--character")):
        name = f"deep_{kind}.json"
        write(d, name, '{"x": ' + deep(100000) + "}")
        arg = "./" + name if kind == "profile" else name
        check(f"{kind} 100000 deep", ["walk.bvh", flag, arg, "-o", "out"], d, 1,
              f"{name}: invalid JSON: nesting deeper than 64 levels at line 1, column 70")
    write(d, "deep64.json", '{"x": ' + deep(63) + "}")
    check("profile 64 deep is parsed", ["walk.bvh", "--emotion", "./deep64.json", "-o", "out"],
          d, 1, "deep64.json: /x: unknown key")
    write(d, "dup.json", '{"name": "a", "speed": {"tempo_factor": 1.1, "tempo_factor": 0.9}}')
    check("profile duplicate key", ["walk.bvh", "--emotion", "./dup.json", "-o", "out"], d, 1,
          "dup.json: invalid JSON: duplicate key /speed/tempo_factor")
    write(d, "dupmap.json", '{"hips": "Hips", "hips": "Spine"}')
    check("mapping duplicate key", ["walk.bvh", "--map", "dupmap.json", "-o", "out"], d, 1,
          "dupmap.json: invalid JSON: duplicate key /hips")
    write(d, "dupchar.json", '{"animations": {"*": {}, "w": {"main_effector": "head", '
          '"effector_targets": [{}, {"effector": "a", "effector": "b"}]}}}')
    check("character duplicate key", ["walk.bvh", "--character", "dupchar.json", "-o", "out"],
          d, 1, "dupchar.json: invalid JSON: duplicate key /animations/w/effector_targets/1/effector")
    write(d, "dup.gltf", tiny_gltf().replace('"scene": 0', '"scene": 0, "scene": 0'))
    check("gltf duplicate key", ["dup.gltf", "-o", "out"], d, 2,
          "dup.gltf: invalid JSON: duplicate key /scene")


def case_files():
    d = scratch()
    copy_sample("walk.bvh", d)
    fifo_gltf = tiny_gltf().replace(tiny_gltf().split('"uri": "')[1].split('"')[0], "pipe.bin")
    write(d, "fifo.gltf", fifo_gltf)
    os.mkfifo(os.path.join(d, "pipe.bin"))
    check("fifo as glTF buffer", ["fifo.gltf", "-o", "out"], d, 2,
          "pipe.bin: expected a regular file, found a FIFO", timeout=30)
    os.mkfifo(os.path.join(d, "pipe.json"))
    check("fifo as profile", ["walk.bvh", "--emotion", "./pipe.json", "-o", "out"], d, 1,
          "pipe.json: expected a regular file, found a FIFO", timeout=30)
    check("fifo as input", ["pipe.json", "-o", "out"], d, 2,
          "expected a .bvh, .gltf, .glb, .fbx or .dae file", timeout=30)
    os.mkfifo(os.path.join(d, "pipe.bvh"))
    check("fifo as BVH input", ["pipe.bvh", "-o", "out"], d, 2,
          "pipe.bvh: expected a regular file, found a FIFO", timeout=30)
    for flag, value in (("--emotion", "/dev/zero"), ("--map", "/dev/zero"),
                        ("--character", "/dev/zero")):
        check(f"/dev/zero as {flag}", ["walk.bvh", flag, value, "-o", "out"], d, 1,
              "/dev/zero: expected a regular file, found a character device", timeout=30)
    check("/dev/zero as @list", ["@/dev/zero", "-o", "out"], d, 1,
          "/dev/zero: expected a regular file, found a character device", timeout=30)
    with open("/dev/zero", "rb") as zero:
        check("/dev/zero as standard input list", ["-", "-o", "out"], d, 1,
              "<stdin>: expected an input list of at most 16777216 bytes, found more",
              timeout=30, stdin=zero)
    os.mkdir(os.path.join(d, "folder.json"))
    check("folder as profile", ["walk.bvh", "--emotion", "./folder.json", "-o", "out"], d, 1,
          "folder.json: expected a regular file, found a folder")
    sizes = {"big.gltf": 1536 << 20, "big.bvh": (1 << 30) + 1, "big.json": (16 << 20) + 1,
             "bigmap.json": (16 << 20) + 1, "biglist.txt": (16 << 20) + 1}
    for name, size in sizes.items():
        with open(os.path.join(d, name), "wb") as f:
            f.truncate(size)  # sparse: no disk used
    check("1.5 GB sparse .gltf", ["big.gltf", "-o", "out"], d, 2,
          f"big.gltf: expected a glTF file of at most 1073741824 bytes, found {1536 << 20}")
    check("1 GiB + 1 BVH", ["big.bvh", "-o", "out"], d, 2,
          "big.bvh: expected a BVH file of at most 1073741824 bytes, found 1073741825")
    check("16 MiB + 1 profile", ["walk.bvh", "--emotion", "./big.json", "-o", "out"], d, 1,
          "big.json: expected an emotion profile of at most 16777216 bytes, found 16777217")
    check("16 MiB + 1 mapping", ["walk.bvh", "--map", "bigmap.json", "-o", "out"], d, 1,
          "bigmap.json: expected a mapping file of at most 16777216 bytes, found 16777217")
    check("16 MiB + 1 list", ["@biglist.txt", "-o", "out"], d, 1,
          "biglist.txt: expected an input list of at most 16777216 bytes, found 16777217")


def case_overwrite():
    d = scratch()
    copy_sample("walk.bvh", d)
    shutil.copyfile(os.path.join(SOURCE, "emotions", "sad.json"), os.path.join(d, "sad.json"))
    write(d, "rig.json", '{"hips": "Hips"}')
    write(d, "actor.json", '{"mapping": {"hips": "Hips"}}')
    check("map --write-json INPUT", ["map", "walk.bvh", "--write-json", "walk.bvh"], d, 1,
          "walk.bvh: would overwrite the input walk.bvh; choose another --write-json path")
    check("map --write-json MAP", ["map", "walk.bvh", "--map", "rig.json", "--write-json",
                                   "./rig.json"], d, 1,
          "./rig.json: would overwrite the mapping file rig.json")
    check("analyze -o INPUT", ["analyze", "--neutral", "walk.bvh", "--emotional", "walk.bvh",
                               "-o", "walk.bvh"], d, 1,
          "walk.bvh: would overwrite the neutral take walk.bvh")
    check("analyze --leave-one-out INPUT", ["analyze", "--neutral", "walk.bvh", "--emotional",
                                            "walk.bvh", "--leave-one-out", "./walk.bvh"], d, 1,
          "./walk.bvh: would overwrite the neutral take walk.bvh")
    check("segment --map rig.json -o rig.json", ["segment", "walk.bvh", "--map", "rig.json",
                                                 "-o", "rig.json"], d, 1,
          "rig.json: would overwrite the mapping file rig.json")
    check("segment --character -o", ["segment", "walk.bvh", "--character", "actor.json", "-o",
                                     "actor.json"], d, 1,
          "actor.json: would overwrite the character file actor.json")
    check("segment -o INPUT", ["segment", "walk.bvh", "-o", "walk.bvh"], d, 1,
          "walk.bvh: would overwrite the input walk.bvh")
    shutil.copyfile(os.path.join(d, "sad.json"), os.path.join(d, "walk.report.json"))
    check("profile named like the report", ["walk.bvh", "--emotion", "./walk.report.json"], d,
          1, "would overwrite the emotion profile ./walk.report.json")
    write(d, "walk.report.json", '{"hips": "Hips"}')
    check("mapping named like the report", ["walk.bvh", "--map", "walk.report.json"], d, 1,
          "would overwrite the mapping file walk.report.json")
    write(d, "walk.report.json", '{"mapping": {"hips": "Hips"}}')
    check("character file named like the report", ["walk.bvh", "--character",
                                                    "walk.report.json"], d, 1,
          "would overwrite the character file walk.report.json")
    write(d, "walk.report.json", "walk.bvh\n")
    check("list named like the report", ["@walk.report.json"], d, 1,
          "would overwrite the input list walk.report.json")
    doc = json.loads(tiny_gltf())
    data = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    doc["buffers"][0]["uri"] = "ext.report.json"
    write(d, "ext.gltf", json.dumps(doc))
    write(d, "ext.report.json", data)
    check("glTF buffer named like the report", ["ext.gltf"], d, 2,
          f"ext.report.json: would overwrite a buffer or image file of ext.gltf "
          f"{os.path.realpath(d)}/ext.report.json")
    os.remove(os.path.join(d, "walk.report.json"))
    os.symlink("sad.json", os.path.join(d, "walk.report.json"))
    check("report path a link to the profile", ["walk.bvh", "--emotion", "./sad.json"], d, 1,
          "would overwrite the emotion profile ./sad.json")


def glb_is_complete(path):
    with open(path, "rb") as f:
        data = f.read()
    return len(data) >= 12 and data[:4] == b"glTF" and struct.unpack("<I", data[8:12])[0] == len(data)


def outputs_complete(case, folder, expected):
    names = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
    if names != sorted(expected):
        fail(case, f"outputs {names}, expected {sorted(expected)}")
    for name in names:
        path = os.path.join(folder, name)
        if name.endswith(".glb") and not glb_is_complete(path):
            fail(case, f"{name} is not a complete .glb")
        if name.endswith(".json") or name.endswith(".gltf"):
            try:
                with open(path, encoding="utf-8") as f:
                    json.load(f)
            except (ValueError, UnicodeDecodeError) as e:
                fail(case, f"{name} is not complete JSON: {e}")


def case_environment():
    d = scratch()
    copy_sample("walk.bvh", d)
    copy_sample("wave.gltf", d)
    emotions = ("angry", "happy", "sad")
    expected = [f"walk.{e}.glb" for e in emotions] + [f"wave.{e}.gltf" for e in emotions] + \
        ["walk.report.json", "wave.report.json"]
    rc, _, _ = run(f"'{BINARY}' walk.bvh wave.gltf -j 2 -v -o out 2>&-", d, shell=True)
    if rc != 0:
        fail("standard error closed", f"exit code {rc}")
    outputs_complete("standard error closed", os.path.join(d, "out"), expected)
    print("ok   standard error closed")
    shutil.rmtree(os.path.join(d, "out"))
    rc, _, _ = run(f"'{BINARY}' segment walk.bvh -o out.json >&- 2>&- <&-", d, shell=True)
    if rc != 0:
        fail("all standard descriptors closed", f"exit code {rc}")
    outputs_complete("all standard descriptors closed", d,
                     ["walk.bvh", "wave.gltf", "out.json"])
    os.remove(os.path.join(d, "out.json"))
    print("ok   all standard descriptors closed")

    stem = "w" * 230
    copy_sample("walk.bvh", d, stem + ".bvh")
    check("long output names", [stem + ".bvh", "--emotion", "sad", "-o", "long"], d, 0, "",
          new_files=[f"long/{stem}.sad.glb", f"long/{stem}.report.json"])
    os.remove(os.path.join(d, stem + ".bvh"))
    shutil.rmtree(os.path.join(d, "long"))

    # Stale temporaries: one of a dead process of this host is removed, the others stay.
    libc = ctypes.CDLL(None)
    libc.gethostid.restype = ctypes.c_long
    host = "%08x" % (libc.gethostid() & 0xFFFFFFFF)
    dead = subprocess.Popen(["true"])
    dead.wait()
    out = os.path.join(d, "stale")
    os.mkdir(out)
    stale = f".emotionize-{host}-{dead.pid}-3.tmp"
    other_host = "0" * 8 if host != "0" * 8 else "1" * 8
    kept = [f".emotionize-{host}-{os.getpid()}-0.tmp", f".emotionize-{other_host}-{dead.pid}-0.tmp",
            ".emotionize-notes.tmp", "keep.txt"]
    for name in [stale] + kept:
        write(out, name, "partial")
    before = snapshot(d)
    rc, _, err = run([BINARY, "walk.bvh", "--emotion", "sad", "-o", "stale"], d)
    left = sorted(os.listdir(out))
    if rc != 0 or "stale: removed 1 stale temporary file (.emotionize-*.tmp) left by a killed " \
            "run" not in err:
        fail("stale temporaries removed", f"exit code {rc}; stderr {err[-400:]}")
    if stale in left or any(k not in left for k in kept):
        fail("stale temporaries removed", f"folder holds {left}")
    if any(snapshot(d).get(name) != digest for name, digest in before.items()
           if not name.endswith(stale)):
        fail("stale temporaries removed", "another file changed")
    print("ok   stale temporaries removed")

    # SIGINT always ends the run as killed by SIGINT (a shell shows 130), whenever it comes.
    takes = 60
    for i in range(takes):
        copy_sample("walk.bvh", d, f"take{i}.bvh")
    interrupted = 0
    for delay in (0.0, 0.005, 0.02, 0.05):
        folder = os.path.join(d, f"int{delay}")
        p = subprocess.Popen([BINARY] + [f"take{i}.bvh" for i in range(takes)] +
                             ["-j", "2", "-q", "-o", folder], cwd=d, stderr=subprocess.PIPE)
        # From the first output on, so the signal meets writes in flight on any machine.
        while p.poll() is None and not (os.path.isdir(folder) and os.listdir(folder)):
            time.sleep(0.001)
        time.sleep(delay)
        if p.poll() is not None:
            print(f"skip SIGINT {delay} s after the first output: the run had ended")
            continue
        interrupted += 1
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        if p.returncode != -signal.SIGINT:
            fail(f"SIGINT +{delay} s", f"returncode {p.returncode}, expected killed by "
                 f"SIGINT; stderr {err[-300:]!r}")
        if os.path.isdir(folder):
            for name in os.listdir(folder):
                if name.startswith("."):
                    fail(f"SIGINT +{delay} s", f"temporary left: {name}")
        print(f"ok   SIGINT {delay} s after the first output")
    if interrupted == 0:
        fail("SIGINT", "every run ended before the signal; the batch is too short")


def case_task_limit():
    if os.geteuid() != 0 or shutil.which("setpriv") is None:
        print("skip: the task limit test runs the tool as user nobody (root and setpriv needed; "
              "RLIMIT_NPROC is not enforced for root)")
        return
    d = scratch()
    for i in range(4):
        copy_sample("walk.bvh", d, f"take{i}.bvh")
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")  # LSan needs a thread at exit
    expected = [f"take{i}.{e}.glb" for i in range(4) for e in ("angry", "happy", "sad")] + \
        [f"take{i}.report.json" for i in range(4)]
    for limit, message in ((1, "cannot start the interrupt handler thread"),
                           (2, "started 0 of 4 parallel jobs"),
                           (3, "started 1 of 4 parallel jobs")):
        out = f"out{limit}"
        # RLIMIT_NPROC counts the tasks of the real user id: a fresh unprivileged user (nobody)
        # runs nothing else, so a limit of N allows the main thread and N - 1 more.
        command = (f"ulimit -u {limit} && exec setpriv --reuid=65534 --regid=65534 "
                   f"--clear-groups '{BINARY}' take0.bvh take1.bvh take2.bvh take3.bvh -j 400 "
                   f"-o {out}")
        rc, _, err = run(["bash", "-c", command], d, env=env)
        case = f"task limit {limit}"
        if rc != 0:
            fail(case, f"exit code {rc}; stderr {err[-400:]}")
        if message not in err:
            fail(case, f"expected '{message}' in {err[-400:]}")
        for mark in SANITIZER_MARKS:
            if mark in err:
                fail(case, f"sanitizer report: {err[-800:]}")
        outputs_complete(case, os.path.join(d, out), expected)
        print(f"ok   {case}")


def case_sigkill():
    d = scratch()
    count = 24
    for i in range(count):
        copy_sample("walk.bvh", d, f"take{i:02d}.bvh")
    inputs = snapshot(d)
    argv = [BINARY] + [f"take{i:02d}.bvh" for i in range(count)] + ["-j", "16", "-q", "-o", "out"]
    p = subprocess.Popen(argv, cwd=d, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while time.time() < deadline and p.poll() is None:
        if os.path.isdir(os.path.join(d, "out")) and len(os.listdir(os.path.join(d, "out"))) >= 8:
            break
        time.sleep(0.01)
    p.send_signal(signal.SIGKILL)
    p.wait()
    # What a SIGKILL can leave: complete outputs and this tool's temporaries, never a partial
    # file under an output name. Plant the temporary a kill inside a write leaves, so the
    # clean-up is tested even when this kill fell between writes.
    out = os.path.join(d, "out")
    os.makedirs(out, exist_ok=True)
    libc = ctypes.CDLL(None)
    libc.gethostid.restype = ctypes.c_long
    host = "%08x" % (libc.gethostid() & 0xFFFFFFFF)
    write(out, f".emotionize-{host}-{p.pid}-99.tmp", "partial")
    for name in os.listdir(out):
        if not name.startswith(".emotionize-") and name.endswith(".glb") and \
                not glb_is_complete(os.path.join(out, name)):
            fail("SIGKILL", f"partial output under a final name: {name}")
    rc, _, err = run(argv, d, timeout=300)
    if rc != 0:
        fail("run again after SIGKILL", f"exit code {rc}; {err[-300:]}")
    expected = [f"take{i:02d}.{e}.glb" for i in range(count) for e in ("angry", "happy", "sad")] \
        + [f"take{i:02d}.report.json" for i in range(count)]
    outputs_complete("run again after SIGKILL", out, expected)
    after = snapshot(d)
    for name, digest in inputs.items():
        if after.get(name) != digest:
            fail("SIGKILL", f"input {name} changed")
    print("ok   SIGKILL a -j 16 batch, then run again in the same folder")


def case_gltf_rules():
    d = scratch()
    text, data = glb_doc()
    write(d, "v1.glb", glb(text, (data,), version=1))
    check("glb version 1", ["v1.glb", "-o", "out"], d, 2,
          "v1.glb: expected .glb container version 2, found 1")
    two = glb(text, (data, data))
    write(d, "twobin.glb", two)
    second = 12 + 8 + ((len(text) + 3) // 4) * 4 + 8 + len(data)
    check("glb second BIN chunk", ["twobin.glb", "-o", "out"], d, 2,
          f"twobin.glb: a second BIN chunk at byte {second}; a .glb holds at most one")
    one = glb(text, (data,))
    write(d, "trailing.glb", one + b"\0\0\0\0")
    check("glb trailing bytes", ["trailing.glb", "-o", "out"], d, 2,
          f"trailing.glb: the header says {len(one)} bytes, the file has {len(one) + 4}: 4 bytes "
          "after the end of the container")
    write(d, "v1.gltf", tiny_gltf(version="1.0"))
    check("asset.version 1.0", ["v1.gltf", "-o", "out"], d, 2,
          'v1.gltf: asset.version: expected glTF version "2.<minor>", found "1.0"')
    write(d, "negative.gltf", tiny_gltf(view_offset=-16))
    check("byteOffset -16", ["negative.gltf", "-o", "out"], d, 2,
          "negative.gltf: bufferViews[0].byteOffset: expected a non-negative integer, found -16")
    write(d, "fraction.gltf", tiny_gltf(children=[1.5]))
    check("child index 1.5", ["fraction.gltf", "-o", "out"], d, 2,
          "fraction.gltf: nodes[0].children[0]: expected a non-negative integer, found 1.5")
    write(d, "wrap.gltf", tiny_gltf(children=[4294967296]))
    check("child index 2^32", ["wrap.gltf", "-o", "out"], d, 2,
          "wrap.gltf: nodes[0].children[0]: expected an integer of at most 2147483647, found "
          "4294967296")
    with open(os.path.join(SAMPLES, "wave.gltf"), "rb") as f:
        write(d, "bom.gltf", b"\xef\xbb\xbf" + f.read())
    check("UTF-8 BOM in glTF", ["map", "bom.gltf"], d, 0, "")
    write(d, "bom.bvh", b"\xef\xbb\xbf" + walk_text())
    check("UTF-8 BOM in BVH", ["map", "bom.bvh"], d, 0, "")
    write(d, "bomerror.bvh", b"\xef\xbb\xbfHIERARCH\n")
    err = check("BVH error after a BOM has no invisible character", ["bomerror.bvh", "-o", "out"],
                d, 2, "bomerror.bvh:1:1: expected HIERARCHY, found 'HIERARCH'")
    if "\ufeff" in err:
        fail("BVH error after a BOM has no invisible character", "the message shows the BOM")


CASES = {name[len("case_"):]: f for name, f in globals().items() if name.startswith("case_")}
if CLASS not in CASES:
    sys.exit(f"unknown class {CLASS}; expected one of {', '.join(CASES)}")
try:
    CASES[CLASS]()
finally:
    for folder in SCRATCH:
        shutil.rmtree(folder, ignore_errors=True)
if failures:
    print(f"{len(failures)} failure(s) in class {CLASS}", file=sys.stderr)
    sys.exit(1)
