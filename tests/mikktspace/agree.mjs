// Agreement of core/mikktspace.h with the reference MikkTSpace (npm `mikktspace`, pinned
// in tests/package-lock.json): runs the reference on the corners of every NAME.bin that
// mikk_cases wrote and compares per corner with gsbump's tangents.
//
//   node agree.mjs DIR [--expect-disagreement]
//
// Goal per corner: where the reference gives a direction, the angle between the tangents
// is at most 0.01 degrees and the sign is the same; where it gives none (a zero vector,
// or its default (1,0,0) with sign -1 on a corner gsbump flags kMikkDefault), gsbump has
// kMikkDefault and tangent (1,0,0). A corner gsbump flags default while the reference
// gives another direction fails. Prints one line per case and the totals; exit 1 when
// any corner misses the goal (with --expect-disagreement: exit 0 exactly when some does,
// for the fault-injection tests).
import { readdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);
const { generateTangents } = require('mikktspace');

const kGoalDeg = 0.01;
const kDefault = 2;
const dir = process.argv[2];
const expectDisagreement = process.argv.includes('--expect-disagreement');

function angleDeg(a, b) {
  const cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
  return Math.atan2(Math.hypot(cx, cy, cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) * 180 / Math.PI;
}

let failedCases = 0, corners = 0, worst = 0, signs = 0, defaults = 0;
const angles = [];
for (const file of readdirSync(dir).filter((f) => f.endsWith('.bin')).sort()) {
  const buf = readFileSync(path.join(dir, file));
  const c = buf.readUInt32LE(0);
  const f32 = (offset, n) => new Float32Array(buf.buffer.slice(buf.byteOffset + offset, buf.byteOffset + offset + 4 * n));
  let o = 4;
  const P = f32(o, 3 * c); o += 12 * c;
  const N = f32(o, 3 * c); o += 12 * c;
  const UV = f32(o, 2 * c); o += 8 * c;
  const ours = f32(o, 4 * c); o += 16 * c;
  const flags = buf.subarray(o, o + c);
  const ref = generateTangents(P, N, UV);
  let caseWorst = 0, bad = 0, caseSigns = 0, caseDefaults = 0, firstBad = '';
  for (let i = 0; i < c; ++i) {
    const r = [ref[4 * i], ref[4 * i + 1], ref[4 * i + 2]], g = [ours[4 * i], ours[4 * i + 1], ours[4 * i + 2]];
    const rLen = Math.hypot(...r);
    const ourDefault = (flags[i] & kDefault) !== 0;
    const refDefault = rLen < 0.5 || (r[0] === 1 && r[1] === 0 && r[2] === 0 && ref[4 * i + 3] === -1);
    let ok = true;
    if (ref[4 * i + 3] !== ours[4 * i + 3]) { ok = false; ++caseSigns; }
    if (ourDefault) {
      ++caseDefaults;
      if (!refDefault || g[0] !== 1 || g[1] !== 0 || g[2] !== 0) ok = false;
    } else if (rLen < 0.5) {
      ok = false;
    } else {
      const a = angleDeg(r, g);
      angles.push(a);
      caseWorst = Math.max(caseWorst, a);
      if (!(a <= kGoalDeg)) ok = false;
    }
    if (!ok) {
      if (!bad) firstBad = ` first at corner ${i}: ref ${Array.from(ref.subarray(4 * i, 4 * i + 4)).map((x) => x.toFixed(6))} ours ${Array.from(ours.subarray(4 * i, 4 * i + 4)).map((x) => x.toFixed(6))} flags ${flags[i]}`;
      ++bad;
    }
  }
  corners += c; signs += caseSigns; defaults += caseDefaults; worst = Math.max(worst, caseWorst);
  if (bad) ++failedCases;
  if (bad || !file.startsWith('random-'))
    console.log(`${bad ? 'FAIL' : 'ok  '} ${file.slice(0, -4)}: ${c} corners, worst ${caseWorst.toExponential(2)} deg, ${caseSigns} sign differences, ${caseDefaults} default${bad ? `, ${bad} corners off goal;${firstBad}` : ''}`);
}
angles.sort((a, b) => a - b);
const pct = (p) => (angles.length ? angles[Math.min(angles.length - 1, Math.floor(p * angles.length))] : 0);
console.log(`total: ${corners} corners, ${angles.length} with a reference direction: median ${pct(0.5).toExponential(2)} deg, 99th percentile ${pct(0.99).toExponential(2)}, worst ${worst.toExponential(2)} deg (goal ${kGoalDeg}); ${signs} sign differences; ${defaults} default corners; ${failedCases} failing cases`);
if (expectDisagreement) {
  console.log(failedCases ? 'the injected fault is caught' : 'FAIL: the injected fault was not caught');
  process.exit(failedCases ? 0 : 1);
}
process.exit(failedCases ? 1 : 0);
