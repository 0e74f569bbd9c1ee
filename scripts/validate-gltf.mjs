#!/usr/bin/env node
// Runs the Khronos glTF-Validator (npm package gltf-validator, installed by `npm ci` in the repo)
// on each file given and prints one JSON document on stdout:
//   { "files": [ { "path", "errors", "warnings", "infos", "hints",
//                  "messages": [ { "code", "severity", "pointer", "message" } ] } ] }
// severity: 0 error, 1 warning, 2 info, 3 hint (the validator's own numbering).
// A file that cannot be read or parsed at all is reported with "errors": 1 and code
// "CANNOT_VALIDATE", so a test sees it as a failure of that file.
// Exit code: 0 whenever the validator could run (whatever it found); 2 on usage errors; 3 when
// the gltf-validator package is missing.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);

let validator;
try {
  validator = require('gltf-validator');
} catch (error) {
  process.stderr.write(`validate-gltf: cannot load the npm package gltf-validator (${error.message});` +
    ' run `npm ci` in the repository\n');
  process.exit(3);
}

const files = process.argv.slice(2);
if (files.length === 0) {
  process.stderr.write('usage: validate-gltf.mjs FILE.gltf|FILE.glb...\n');
  process.exit(2);
}

async function validateOne(file) {
  try {
    const bytes = await readFile(file);
    const report = await validator.validateBytes(new Uint8Array(bytes), {
      uri: path.basename(file),
      maxIssues: 0, // no limit
      externalResourceFunction: (uri) =>
        readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))),
    });
    const issues = report.issues;
    return {
      path: file,
      errors: issues.numErrors,
      warnings: issues.numWarnings,
      infos: issues.numInfos,
      hints: issues.numHints,
      messages: issues.messages.map((m) => ({
        code: m.code,
        severity: m.severity,
        pointer: m.pointer ?? '',
        message: m.message,
      })),
    };
  } catch (error) {
    return {
      path: file,
      errors: 1,
      warnings: 0,
      infos: 0,
      hints: 0,
      messages: [{ code: 'CANNOT_VALIDATE', severity: 0, pointer: '', message: String(error) }],
    };
  }
}

const results = [];
for (const file of files) {
  results.push(await validateOne(file));
}
process.stdout.write(JSON.stringify({ files: results }, null, 1) + '\n');
