// Validates glTF and GLB files with the Khronos glTF-Validator (npm gltf-validator,
// pinned in tests/package.json; `bash scripts/bootstrap.sh test` installs it).
//
//   node tests/export/validate.mjs FILE...
//
// One line per file: "validate: FILE: N errors, N warnings, N infos, N hints", then one
// line per issue ("  SEVERITY CODE POINTER: MESSAGE"). Exit 1 when any file has an
// error (numErrors > 0) or cannot be validated at all; warnings are printed, not failed.
import { readFile } from "node:fs/promises";
import path from "node:path";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const validator = require("gltf-validator");
const severities = ["error", "warning", "info", "hint"];

async function validate(file) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    format: file.toLowerCase().endsWith(".glb") ? "glb" : "gltf",
    maxIssues: 0,  // no limit
    // Resources a .gltf references by relative URI (gsbump's exports are self-contained).
    externalResourceFunction: (uri) => readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const i = report.issues;
  console.log(`validate: ${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages) console.log(`  ${severities[m.severity] ?? m.severity} ${m.code} ${m.pointer ?? ""}: ${m.message}`);
  return i.numErrors;
}

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error("usage: node tests/export/validate.mjs FILE...");
  process.exit(2);
}
let failed = 0;
for (const f of files) {
  try {
    if ((await validate(f)) > 0) ++failed;
  } catch (e) {
    console.log(`validate: ${f}: cannot be validated: ${e}`);
    ++failed;
  }
}
process.exit(failed ? 1 : 0);
