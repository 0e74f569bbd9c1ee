# Imports emotionize outputs with Blender's own importers and prints what Blender made of them
# as one JSON line prefixed "EMOTIONIZE-IMPORT " (Blender prints its own messages around it):
#   {"files": [{"path", "armatures": [{"name", "bones": [names]}],
#               "actions": [{"name", "frame_start", "frame_end"}], "nla_tracks": [names],
#               "scene_fps"}]}
# or {"path", "error"} for a file an importer refused.
# Run: blender --background --factory-startup --python scripts/blender-import.py -- FILE...
# Used by tests/cli/blender_import_test.cpp. Debian's Blender 3.4 needs two shims: its BVH
# importer opens files with mode 'rU', which Python 3.11 refuses, and its glTF importer uses
# numpy.bool, which numpy 1.24 removed.
import builtins
import json
import sys

import bpy
import numpy

_open = builtins.open


def _open_without_u(file, mode='r', *args, **kwargs):
    return _open(file, mode.replace('U', ''), *args, **kwargs)


builtins.open = _open_without_u
if not hasattr(numpy, 'bool'):
    numpy.bool = bool

# Every file is imported into the same scene, as a user combining variants would; each entry
# lists what its import added.
paths = sys.argv[sys.argv.index('--') + 1:] if '--' in sys.argv else []
bpy.ops.wm.read_factory_settings(use_empty=True)
files = []
for path in paths:
    objects_before = set(bpy.data.objects)
    actions_before = set(bpy.data.actions)
    try:
        if path.endswith('.bvh'):
            bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True,
                                    update_scene_duration=True)
        else:
            bpy.ops.import_scene.gltf(filepath=path)
    except Exception as error:  # an importer's refusal is what the test reports
        files.append({'path': path, 'error': str(error)})
        continue
    objects = [o for o in bpy.data.objects if o not in objects_before]
    armatures = [{'name': o.name, 'bones': [b.name for b in o.data.bones]}
                 for o in objects if o.type == 'ARMATURE']
    actions = [{'name': a.name, 'frame_start': a.frame_range[0], 'frame_end': a.frame_range[1]}
               for a in bpy.data.actions if a not in actions_before]
    tracks = [t.name for o in objects if o.animation_data for t in o.animation_data.nla_tracks]
    files.append({'path': path, 'armatures': armatures, 'actions': actions, 'nla_tracks': tracks,
                  'scene_fps': bpy.context.scene.render.fps})
print('EMOTIONIZE-IMPORT ' + json.dumps({'files': files}), flush=True)
