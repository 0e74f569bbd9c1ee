#!/usr/bin/env node
// Validates emotionize reports against docs/report.schema.json (JSON Schema draft 2020-12) with
// ajv (installed by `npm ci` in the repository). Prints one line per file: "ok PATH", or
// "invalid PATH" followed by one indented line per problem ("  /animations/0/fps: must be
// number").
// Exit code: 0 when every file is valid; 1 when some file is invalid or unreadable; 2 on usage
// errors; 3 when the ajv package is missing.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);

let Ajv2020;
try {
  Ajv2020 = require('ajv/dist/2020').default;
} catch (error) {
  process.stderr.write(`validate-report: cannot load the npm package ajv (${error.message});` +
    ' run `npm ci` in the repository\n');
  process.exit(3);
}

const files = process.argv.slice(2);
if (files.length === 0) {
  process.stderr.write('usage: validate-report.mjs REPORT.json...\n');
  process.exit(2);
}

const here = path.dirname(fileURLToPath(import.meta.url));
const schemaPath = path.join(here, '..', 'docs', 'report.schema.json');
const schema = JSON.parse(await readFile(schemaPath, 'utf8'));
const validate = new Ajv2020({ allErrors: true, strict: true }).compile(schema);

let failed = false;
for (const file of files) {
  let report;
  try {
    report = JSON.parse(await readFile(file, 'utf8'));
  } catch (error) {
    process.stdout.write(`invalid ${file}\n  cannot read: ${error.message}\n`);
    failed = true;
    continue;
  }
  if (validate(report)) {
    process.stdout.write(`ok ${file}\n`);
    continue;
  }
  failed = true;
  process.stdout.write(`invalid ${file}\n`);
  for (const problem of validate.errors) {
    const detail = problem.params && Object.keys(problem.params).length > 0
      ? ` (${JSON.stringify(problem.params)})` : '';
    process.stdout.write(`  ${problem.instancePath || '/'}: ${problem.message}${detail}\n`);
  }
}
process.exit(failed ? 1 : 0);
