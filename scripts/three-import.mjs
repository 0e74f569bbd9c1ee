#!/usr/bin/env node
// Imports glTF files (.glb, or .gltf with embedded data) into one three.js scene with three's
// GLTFLoader, as a web engine would, and prints what it got as JSON on standard output:
//   {"files": [{"path", "clips": [{"name", "duration", "tracks"}], "skinned_meshes", "bones"}],
//    "scene_clip_names": [every clip name in the scene, in load order]}
// A file the loader refuses is printed with an "error" instead. Used by the tests
// (tests/cli/threejs_import_test.cpp); needs `npm ci` (three is a devDependency).
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const loader = new GLTFLoader();
const scene = new THREE.Scene();
const files = [];
const sceneClipNames = [];

for (const path of process.argv.slice(2)) {
  const bytes = readFileSync(path);
  const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  try {
    const gltf = await loader.parseAsync(path.endsWith('.gltf') ? bytes.toString('utf8') : data, '');
    scene.add(gltf.scene);
    let skinnedMeshes = 0;
    let bones = 0;
    gltf.scene.traverse((object) => {
      if (object.isSkinnedMesh) skinnedMeshes += 1;
      if (object.isBone) bones += 1;
    });
    const clips = gltf.animations.map((clip) => ({
      name: clip.name, duration: clip.duration, tracks: clip.tracks.length,
    }));
    sceneClipNames.push(...clips.map((clip) => clip.name));
    files.push({ path, clips, skinned_meshes: skinnedMeshes, bones });
  } catch (error) {
    files.push({ path, error: String(error && error.message ? error.message : error) });
  }
}
process.stdout.write(JSON.stringify({ files, scene_clip_names: sceneClipNames }) + '\n');
