// Writes protocol/vectors/implicit-segments.json: what a client of protocol 2 holds for an
// avatar after it was sent some segments and time went on, with clips that go on (`goes_on`,
// set on a copy of scenarios/motions/default.json as the file states). Computed with the page's
// SegmentTrack (web/src/motion.js); the C++ test (tests/clients/BotMotionTest.cpp) checks the
// same cases against the bot's AvatarMirror and the server's own rule (followingSegment).
// Run: node protocol/js/tools/make-implicit-vectors.js
import { readFileSync, writeFileSync } from 'node:fs';
import { MotionLibrary, SegmentTrack } from '../../../web/src/motion.js';

const repo = new URL('../../../', import.meta.url);
const libraryPath = 'scenarios/motions/default.json';
const doc = JSON.parse(readFileSync(new URL(libraryPath, repo), 'utf8'));
// A chain a -> b -> c of distinct clips, each one of the one before's `next`.
const byId = new Map(doc.clips.map((c) => [c.id, c]));
let chain = null;
for (const c of doc.clips) {
  const n = c.next.find((id) => id !== c.id && byId.get(id).next.some((m) => m !== id && m !== c.id));
  if (n !== undefined) {
    chain = [c.id, n, byId.get(n).next.find((m) => m !== n && m !== c.id)];
    break;
  }
}
const [a, b, c] = chain;
const goesOn = { [a]: b, [b]: c };
for (const [from, to] of Object.entries(goesOn)) byId.get(Number(from)).goes_on = to;
const lib = new MotionLibrary(doc, 'implicit vectors');
const other = byId.get(c).next.find((id) => id !== b) ?? byId.get(c).next[0];
const round = (v, d) => Math.round(v * 10 ** d) / 10 ** d;

const advA = lib.advanceSeconds(a);
const advB = lib.advanceSeconds(b);
// Each case: steps of "add" (a sent segment [clip, start_s, x_m, z_m, yaw_rad]) or "extend"
// (time reaches t_s), then what the client holds.
const cases = [
  ['a clip that goes on, twice: both implicit segments follow',
    [{ add: [a, 1.0, 1.5, -2.0, 0.5] }, { extend: 1.0 + advA + advB + 0.01 }]],
  ['time short of the successor\'s start: nothing is added yet',
    [{ add: [a, 1.0, 1.5, -2.0, 0.5] }, { extend: 1.0 + advA - 0.005 }]],
  ['a sent segment after left-out ones: the gap is filled before it',
    [{ add: [a, 2.0, -3.0, 4.0, -2.9] }, { add: [c, 2.0 + advA + advB, 0, 0, 0] }, { extend: 2.0 + advA + 0.01 }]],
  ['a sent segment replaces the implicit ones at or after its start (within 2 ms)',
    [{ add: [a, 1.0, 0, 0, 3.1] }, { extend: 1.0 + advA + advB + 0.01 }, { add: [other, 1.0 + advA + 0.0004, 5, 6, 1] }]],
  ['a clip without goes_on is followed by nothing',
    [{ add: [c, 1.0, 0, 0, 0] }, { extend: 9.0 }]],
];
// Sent starts are whole milliseconds, as on the wire.
for (const [, steps] of cases) for (const s of steps) if (s.add) s.add[1] = Math.round(s.add[1] * 1000) / 1000;
const out = cases.map(([name, steps]) => {
  const track = new SegmentTrack();
  for (const s of steps) {
    if (s.add) track.add(s.add[0], s.add[1], s.add[2], s.add[3], s.add[4]);
    else track.extend(lib, s.extend);
  }
  const held = [];
  for (let i = 0; i < track.size; ++i) {
    const g = track.segment(i);
    held.push([g.clip, round(g.start_time_s, 9), round(g.x_m, 7), round(g.z_m, 7), round(g.yaw_rad, 7)]);
  }
  return { name, steps, held };
});
const file = {
  format: 'feint-implicit-segment-vectors',
  library: libraryPath,
  goes_on: goesOn,
  tolerance: { start_s: 1e-6, position_m: 1e-4, yaw_rad: 1e-4 },
  cases: out,
};
writeFileSync(new URL('protocol/vectors/implicit-segments.json', repo), `${JSON.stringify(file, null, 1)}\n`);
console.log(`implicit-segments.json: ${out.length} cases, chain ${a} -> ${b} -> ${c}`);
