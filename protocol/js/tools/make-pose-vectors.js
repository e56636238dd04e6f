// Writes protocol/vectors/pose.json: binary pose frames (base64) with their meaning. The valid
// frames are encoded from the rotations below; their "decoded" is what the quantized frame
// means. Run: node protocol/js/tools/make-pose-vectors.js
import { writeFileSync } from 'node:fs';
import { decodePoseSnapshot, encodePoseSnapshot } from '../poseCodec.js';

const axisAngle = (axis, angle) => {
  const n = Math.hypot(...axis);
  const s = Math.sin(angle / 2) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
};
const identity = Array.from({ length: 16 }, () => [0, 0, 0, 1]);
const walking = Array.from({ length: 16 }, (_, part) =>
  axisAngle([Math.sin(part), 1 + (part % 3), Math.cos(part * 0.7)], 0.1 + 0.37 * part));

const frames = [
  ['no avatars', { time_ms: 1000, bounds_min_m: [-50, -1, -50], bounds_max_m: [50, 4, 50], avatars: [] }],
  ['one avatar standing at the origin in the rest pose',
    { time_ms: 65000, bounds_min_m: [-50, -1, -50], bounds_max_m: [50, 4, 50],
      avatars: [{ avatar: 0, root_m: [0, 0.95, 0], rotations: identity }] }],
  ['two avatars mid-motion',
    { time_ms: 4294967295, bounds_min_m: [-20, -1, -30], bounds_max_m: [20, 3, 10],
      avatars: [{ avatar: 3, root_m: [1.234, 0.9, -5.678], rotations: walking },
        { avatar: 65535, root_m: [20, -1, -30], rotations: walking.slice().reverse() }] }],
];
const vectors = frames.map(([name, snapshot]) => {
  const bytes = encodePoseSnapshot(snapshot);
  return { name, encoded: Buffer.from(bytes).toString('base64'), decoded: decodePoseSnapshot(bytes).snapshot, valid: true };
});
const valid = Buffer.from(encodePoseSnapshot(frames[1][1]));
const invalid = (name, mutate, code, field) => {
  const bytes = Buffer.from(valid);
  const out = mutate(bytes) ?? bytes;
  vectors.push({ name, encoded: out.toString('base64'), decoded: null, valid: false, error: { code, field } });
};
invalid('shorter than the header', (b) => b.subarray(0, 20), 'bad_binary', '');
invalid('wrong magic byte', (b) => { b[0] = 0x7b; }, 'bad_binary', '/magic');
invalid('unknown frame kind', (b) => { b[1] = 2; }, 'bad_binary', '/kind');
invalid('other protocol version', (b) => { b[2] = 2; }, 'unsupported_version', '/version');
invalid('flags set', (b) => { b[3] = 1; }, 'bad_value', '/flags');
invalid('bounds min above max', (b) => { b.writeFloatLE(60, 8); }, 'bad_value', '/bounds_max_m/0');
invalid('NaN bound', (b) => { b.writeFloatLE(NaN, 24); }, 'bad_value', '/bounds_max_m/1');
invalid('one byte missing', (b) => b.subarray(0, b.length - 1), 'bad_binary', '/avatars');
invalid('count says two avatars, one sent', (b) => { b.writeUInt16LE(2, 32); }, 'bad_binary', '/avatars');
invalid('rotation component 1023', (b) => { b.writeUInt32LE((3 * 2 ** 30) + (1023 * 2 ** 20) + (511 << 10) + 511, 34 + 8 + 4 * 5); },
  'out_of_range', '/avatars/0/rotations/5');
invalid('rotation whose three smallest exceed unit length', (b) => { b.writeUInt32LE((3 * 2 ** 30) + (1022 * 2 ** 20) + (1022 << 10) + 1022, 34 + 8); },
  'out_of_range', '/avatars/0/rotations/0');
writeFileSync(new URL('../../vectors/pose.json', import.meta.url), `${JSON.stringify(vectors, null, 1)}\n`);
console.log(`${vectors.length} pose vectors`);
