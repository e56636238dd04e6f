// The browser tests' animated capture (test/browser/apng.js): PNG frames become one APNG whose
// chunks a decoder accepts (CRCs, sequence numbers, frame count), first frame as a plain PNG.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { deflateSync } from 'node:zlib';

const { chunk, crc32, encodeApng, pngChunks } = await import('../browser/apng.js');

function png(width, height, grey) {
  const sig = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8;  // bit depth; colour type 0 (grey)
  const rows = Buffer.alloc((width + 1) * height, grey);
  for (let y = 0; y < height; ++y) rows[y * (width + 1)] = 0;  // filter: none
  return Buffer.concat([sig, chunk('IHDR', ihdr), chunk('IDAT', deflateSync(rows)), chunk('IEND', Buffer.alloc(0))]);
}

test('crc32 matches the known check value', () => {
  assert.equal(crc32(Buffer.from('123456789')), 0xcbf43926);
});

test('three frames make an APNG: acTL, a fcTL per frame, IDAT then fdAT in sequence', () => {
  const apng = encodeApng([png(4, 3, 10), png(4, 3, 120), png(4, 3, 250)], 150);
  const chunks = pngChunks(apng);
  assert.deepEqual(chunks.map((c) => c.type), ['IHDR', 'acTL', 'fcTL', 'IDAT', 'fcTL', 'fdAT', 'fcTL', 'fdAT', 'IEND']);
  assert.equal(chunks[1].data.readUInt32BE(0), 3);
  const sequences = chunks.filter((c) => c.type === 'fcTL' || c.type === 'fdAT').map((c) => c.data.readUInt32BE(0));
  assert.deepEqual(sequences, [0, 1, 2, 3, 4]);
  assert.equal(chunks[2].data.readUInt32BE(4), 4);
  assert.equal(chunks[2].data.readUInt16BE(20), 150);
  // Every chunk's CRC holds.
  for (let at = 8; at < apng.length;) {
    const length = apng.readUInt32BE(at);
    const crc = apng.readUInt32BE(at + 8 + length);
    assert.equal(crc32(apng.subarray(at + 4, at + 8 + length)), crc);
    at += 12 + length;
  }
});

test('frames of different sizes are refused, naming the frame', () => {
  assert.throws(() => encodeApng([png(4, 3, 0), png(5, 3, 0)], 100), /frame 1 differs/);
  assert.throws(() => encodeApng([], 100), /needs a frame/);
  assert.throws(() => pngChunks(Buffer.from('GIF89a')), /not a PNG/);
});
