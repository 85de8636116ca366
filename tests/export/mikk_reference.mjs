// The reference MikkTSpace (npm `mikktspace`, pinned in tests/package-lock.json) on the
// de-indexed corners export_test.py writes: IN holds a uint32 corner count c, then c
// positions (3 float32), c normals (3), c texcoords (2, v up); OUT receives c tangents
// (4 float32: xyz, w) exactly as generateTangents returns them.
//
//   node mikk_reference.mjs IN OUT
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { generateTangents } = require('mikktspace');

const buf = readFileSync(process.argv[2]);
const c = buf.readUInt32LE(0);
const f32 = (offset, n) => new Float32Array(buf.buffer.slice(buf.byteOffset + offset, buf.byteOffset + offset + 4 * n));
const P = f32(4, 3 * c), N = f32(4 + 12 * c, 3 * c), UV = f32(4 + 24 * c, 2 * c);
const t = generateTangents(P, N, UV);
writeFileSync(process.argv[3], Buffer.from(t.buffer, t.byteOffset, t.byteLength));
