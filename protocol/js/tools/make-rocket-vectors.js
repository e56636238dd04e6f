// Writes protocol/vectors/rockets.json: rocket event frames (base64, protocol/README.md "Rocket
// events (version 5)") with their meaning. The valid frames are encoded from the meanings below
// and their "decoded" is what the frame means (each re-encodes to its bytes); the refused ones
// are a frame whose fields are kept apart, one field edited, each named after the check it fails.
// Run: node protocol/js/tools/make-rocket-vectors.js
import { writeFileSync } from 'node:fs';
import { decodeRocketEvents, encodeRocketEvents } from '../rocketCodec.js';
import { writeVarint, zigzag } from '../varint.js';

const vectors = [];
function valid(name, meaning) {
  const bytes = encodeRocketEvents(meaning);
  const result = decodeRocketEvents(bytes);
  if (!result.ok) throw new Error(`${name}: ${JSON.stringify(result.error)}`);
  if (!Buffer.from(encodeRocketEvents(result.value)).equals(Buffer.from(bytes))) {
    throw new Error(`${name}: does not re-encode to its bytes`);
  }
  vectors.push({ name, encoded: Buffer.from(bytes).toString('base64'), decoded: result.value, valid: true });
}

const launch = (rocket, shooter, position_m, velocity_mps, life_ms) => ({ rocket, shooter, position_m, velocity_mps, life_ms });
const frame = (time_ms, over) => ({ time_ms, launched: [], ended: [], health: [], ...over });

valid('no rocket events (three empty lists)', frame(1000, {}));
valid('one launch: rocket 41 of player 5, 1.5 m up, flying along +Z at 25 m/s for 4 s',
  frame(300000, { launched: [launch(41, 5, [0, 1.5, -30], [0, 0, 25], 4000)] }));
valid('a hit: rocket 39 hits avatar 7 in the chest for 10 hit points',
  frame(300000, { ended: [{ rocket: 39, outcome: 'hit', position_m: [4.9, 1.3, 5.1], avatar: 7, part: 'chest', damage: 10 }] }));
valid('an obstacle ends rocket 40', frame(300000, { ended: [{ rocket: 40, outcome: 'obstacle', position_m: [0.1, 0.2, 0.3] }] }));
valid('rocket 38 expires', frame(300000, { ended: [{ rocket: 38, outcome: 'expired', position_m: [0, 1, 90] }] }));
valid('health of several avatars, ids ascending by small and large steps',
  frame(61000, {
    health: [{ avatar: 0, health: 100 }, { avatar: 1, health: 0 }, { avatar: 4, health: 90 }, { avatar: 300, health: 12.5 },
      { avatar: 301, health: 100000 }],
  }));
valid("the README's knockout: rocket 77 hits avatar 4 in the chest, its health falls to 0",
  frame(61000, {
    ended: [{ rocket: 77, outcome: 'hit', position_m: [1.48, 1.1, -1.95], avatar: 4, part: 'chest', damage: 10 }],
    health: [{ avatar: 4, health: 0 }],
  }));
valid('all three lists at the ends of their ranges: rocket ids near 2^32-1 (a 5-byte delta), avatar 65535, negative coordinates',
  frame(4294967295, {
    launched: [
      launch(0, 0, [-1000, -1000, -1000], [-1000, -1000, -1000], 0),
      launch(4294967290, 65535, [1000, 1000, 1000], [1000, 1000, 1000], 600000),
      launch(4294967295, 12, [-0.001, 0.001, -12.345], [-0.5, 0, 33.333], 3000),
    ],
    ended: [
      { rocket: 268435456, outcome: 'obstacle', position_m: [-999.999, 0, -0.064] },
      { rocket: 4294967294, outcome: 'hit', position_m: [-3.2, 0.9, -7.25], avatar: 65535, part: 'foot_right', damage: 100000 },
      { rocket: 4294967295, outcome: 'hit', position_m: [1, 2, 3], avatar: 0, part: 'pelvis', damage: 0 },
    ],
    health: [{ avatar: 0, health: 100000 }, { avatar: 65534, health: 0.1 }, { avatar: 65535, health: 0 }],
  }));

// The refused frames: one frame kept as its fields' bytes (a chunk a field, named by its path),
// so that each vector edits one field and names the check it fails.
const varint = (v) => {
  const out = [];
  writeVarint(out, v);
  return out;
};
const u = (field, v) => ({ field, bytes: varint(v) });
const z = (field, v) => ({ field, bytes: varint(zigzag(v)) });
const vec = (field, v) => v.map((c, k) => z(`${field}/${k}`, c));
const base = [
  { field: '/magic', bytes: [0x46] }, { field: '/kind', bytes: [3] }, { field: '/version', bytes: [1] },
  { field: '/flags', bytes: [0] }, { field: '/time', bytes: [0x48, 0xee, 0, 0] },  // 61000
  u('/launched', 2),
  u('/launched/0/rocket', 76), u('/launched/0/shooter', 3), ...vec('/launched/0/position_m', [1500, 1100, -2000]),
  ...vec('/launched/0/velocity_mps', [0, 0, 25000]), u('/launched/0/life_ms', 4000),
  u('/launched/1/rocket', 2), u('/launched/1/shooter', 0), ...vec('/launched/1/position_m', [-30000, 1000, 0]),
  ...vec('/launched/1/velocity_mps', [20000, 0, 0]), u('/launched/1/life_ms', 3000),
  u('/ended', 2),
  u('/ended/0/rocket', 77), u('/ended/0/outcome', 0), ...vec('/ended/0/position_m', [1480, 1100, -1950]),
  u('/ended/0/avatar', 4), u('/ended/0/part', 2), u('/ended/0/damage', 100),
  u('/ended/1/rocket', 3), u('/ended/1/outcome', 1), ...vec('/ended/1/position_m', [100, -200, 300]),
  u('/health', 2),
  u('/health/0/avatar', 4), u('/health/0/health', 0),
  u('/health/1/avatar', 5), u('/health/1/health', 750),
];
const join = (chunks) => Buffer.from(chunks.flatMap((c) => c.bytes));
{
  // The base frame itself must be valid, or the refusals would not be of the check they name.
  const result = decodeRocketEvents(join(base));
  if (!result.ok) throw new Error(`the base frame is refused: ${JSON.stringify(result.error)}`);
  valid('two of each: launches, a hit and an obstacle, health changes', result.value);
}

function refused(name, code, field, bytes) {
  const result = decodeRocketEvents(bytes);
  if (result.ok || result.error.code !== code || result.error.field !== field) {
    throw new Error(`${name}: expected ${code} at '${field}', got ${JSON.stringify(result.ok ? 'ok' : result.error)}`);
  }
  vectors.push({ name, encoded: Buffer.from(bytes).toString('base64'), valid: false, error: { code, field } });
}
// The base frame with the bytes of field `field` replaced.
const edit = (field, bytes) => {
  if (!base.some((c) => c.field === field)) throw new Error(`no field ${field}`);
  return join(base.map((c) => (c.field === field ? { field, bytes } : c)));
};
const set = (field, value) => edit(field, varint(value));
const setZ = (field, value) => edit(field, varint(zigzag(value)));
const edits = (changes) => join(base.map((c) => (Object.hasOwn(changes, c.field) ? { field: c.field, bytes: varint(changes[c.field]) } : c)));
// Varints that are not: longer than needed (a last byte 0), 6 bytes, above 32 bits.
const longer = (v) => {
  const bytes = varint(v);
  bytes[bytes.length - 1] |= 0x80;
  return [...bytes, 0];
};
const SIX_BYTES = [0x80, 0x80, 0x80, 0x80, 0x80, 0];
const ABOVE_32_BITS = [0xff, 0xff, 0xff, 0xff, 0x1f];

const header = join(base.slice(0, 5));
refused('shorter than the rocket events header (the header and two counts)', 'bad_binary', '', Buffer.concat([header, Buffer.from([0, 0])]));
refused('another magic', 'bad_binary', '/magic', edit('/magic', [0x47]));
refused("a continuation frame's kind", 'bad_binary', '/kind', edit('/kind', [2]));
refused('another format version', 'unsupported_version', '/version', edit('/version', [2]));
refused('flags set', 'bad_value', '/flags', edit('/flags', [1]));

refused('the launch count cut short', 'bad_binary', '/launched', Buffer.concat([header, Buffer.from([0x80, 0x80, 0x80])]));
refused('a launch count larger than the bytes can hold', 'bad_binary', '/launched', set('/launched', 9));
refused('the end count longer than needed', 'bad_binary', '/ended', edit('/ended', longer(2)));
refused('an end count larger than the bytes can hold', 'bad_binary', '/ended', set('/ended', 8));
refused('the health count a 6-byte varint', 'bad_binary', '/health', edit('/health', SIX_BYTES));
refused('a health count larger than the bytes can hold', 'bad_binary', '/health', set('/health', 3));
refused('no records after counts of one each', 'bad_binary', '/launched', Buffer.concat([header, Buffer.from([1, 1, 1])]));

// Launch records.
refused('a launch rocket delta longer than needed', 'bad_binary', '/launched/0/rocket', edit('/launched/0/rocket', longer(76)));
refused('a launch rocket delta above 32 bits', 'bad_binary', '/launched/0/rocket', edit('/launched/0/rocket', ABOVE_32_BITS));
refused('a launched rocket id above 2^32-1 by its delta', 'out_of_range', '/launched/1/rocket',
  edits({ '/launched/0/rocket': 4294967295, '/launched/1/rocket': 1 }));
refused('launched rockets out of order (a later delta of 0)', 'bad_value', '/launched/1/rocket', set('/launched/1/rocket', 0));
refused('a shooter a 6-byte varint', 'bad_binary', '/launched/0/shooter', edit('/launched/0/shooter', SIX_BYTES));
refused('a shooter id above 65535', 'out_of_range', '/launched/0/shooter', set('/launched/0/shooter', 65536));
for (const [what, field] of [['launch position', '/launched/0/position_m'], ['launch velocity', '/launched/1/velocity_mps']]) {
  for (let k = 0; k < 3; ++k) {
    refused(`a ${what} component ${k} longer than needed`, 'bad_binary', `${field}/${k}`, edit(`${field}/${k}`, longer(5)));
    const v = k === 1 ? -1000001 : 1000001;
    refused(`a ${what} component ${k} of ${v} (beyond ±1000000)`, 'out_of_range', `${field}/${k}`, setZ(`${field}/${k}`, v));
  }
}
refused('a life longer than needed', 'bad_binary', '/launched/1/life_ms', edit('/launched/1/life_ms', longer(3000)));
refused('a life above 600000 ms', 'out_of_range', '/launched/0/life_ms', set('/launched/0/life_ms', 600001));

// End records.
refused('an end rocket delta a 6-byte varint', 'bad_binary', '/ended/0/rocket', edit('/ended/0/rocket', SIX_BYTES));
refused('an ended rocket id above 2^32-1 by its delta', 'out_of_range', '/ended/1/rocket',
  edits({ '/ended/0/rocket': 4294967000, '/ended/1/rocket': 296 }));
refused('ended rockets out of order (a later delta of 0)', 'bad_value', '/ended/1/rocket', set('/ended/1/rocket', 0));
refused('an outcome longer than needed', 'bad_binary', '/ended/1/outcome', edit('/ended/1/outcome', longer(1)));
refused('outcome 3 (unknown)', 'bad_value', '/ended/1/outcome', set('/ended/1/outcome', 3));
for (let k = 0; k < 3; ++k) {
  refused(`an end position component ${k} above 32 bits`, 'bad_binary', `/ended/0/position_m/${k}`, edit(`/ended/0/position_m/${k}`, ABOVE_32_BITS));
  const v = k === 2 ? 1000001 : -1000001;
  refused(`an end position component ${k} of ${v} (beyond ±1000000)`, 'out_of_range', `/ended/1/position_m/${k}`, setZ(`/ended/1/position_m/${k}`, v));
}
refused("a hit's avatar longer than needed", 'bad_binary', '/ended/0/avatar', edit('/ended/0/avatar', longer(4)));
refused("a hit's avatar id above 65535", 'out_of_range', '/ended/0/avatar', set('/ended/0/avatar', 65536));
refused("a hit's body part longer than needed", 'bad_binary', '/ended/0/part', edit('/ended/0/part', longer(2)));
refused('body part 16 (there are 16, 0..15)', 'out_of_range', '/ended/0/part', set('/ended/0/part', 16));
refused("a hit's damage a 6-byte varint", 'bad_binary', '/ended/0/damage', edit('/ended/0/damage', SIX_BYTES));
refused('damage above 1000000 tenths', 'out_of_range', '/ended/0/damage', set('/ended/0/damage', 1000001));

// Health records.
refused('a health avatar delta longer than needed', 'bad_binary', '/health/0/avatar', edit('/health/0/avatar', longer(4)));
refused('a health avatar id above 65535', 'out_of_range', '/health/0/avatar', set('/health/0/avatar', 65536));
refused('a health avatar id above 65535 by its delta', 'out_of_range', '/health/1/avatar',
  edits({ '/health/0/avatar': 65535, '/health/1/avatar': 1 }));
refused('two health records of one avatar (a later delta of 0)', 'bad_value', '/health/1/avatar', set('/health/1/avatar', 0));
refused('a health value longer than needed', 'bad_binary', '/health/0/health', edit('/health/0/health', longer(0)));
refused('a health above 1000000 tenths', 'out_of_range', '/health/1/health', set('/health/1/health', 1000001));
refused('the last varint cut short', 'bad_binary', '/health/1/health', join(base).subarray(0, -1));
refused('a byte after the last health record', 'bad_binary', '/health', Buffer.concat([join(base), Buffer.from([0])]));

writeFileSync(new URL('../../vectors/rockets.json', import.meta.url), `${JSON.stringify(vectors, null, 1)}\n`);
const validCount = vectors.filter((v) => v.valid).length;
console.log(`${vectors.length} rocket event vectors: ${validCount} valid, ${vectors.length - validCount} refused`);
