// An animated PNG (APNG) from PNG frames of one size, as the browser tests' screenshots are:
// the first frame's IHDR, an acTL, then each frame's fcTL and its image data (IDAT for the
// first frame, fdAT after), CRC-32 on every chunk. A viewer without APNG shows the first frame.

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);

const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; ++n) {
    let c = n;
    for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

/** CRC-32 (ISO 3309, as PNG uses) of the bytes. */
export function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** The chunks of a PNG, [{type, data}], in order; throws on a file that is not one. */
export function pngChunks(png) {
  if (png.length < 8 || !png.subarray(0, 8).equals(SIGNATURE)) throw new Error('not a PNG');
  const chunks = [];
  for (let at = 8; at < png.length;) {
    const length = png.readUInt32BE(at);
    const type = png.toString('latin1', at + 4, at + 8);
    chunks.push({ type, data: png.subarray(at + 8, at + 8 + length) });
    at += 12 + length;
  }
  return chunks;
}

/** One PNG chunk: length, type, data and the CRC over type and data. */
export function chunk(type, data) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'latin1');
  const tail = Buffer.alloc(4);
  tail.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
  return Buffer.concat([head, data, tail]);
}

/** An APNG of the frames (PNG buffers of one size), each shown `delayMs`, looping forever. */
export function encodeApng(frames, delayMs) {
  if (frames.length === 0) throw new Error('an animation needs a frame');
  const parsed = frames.map(pngChunks);
  const ihdr = parsed[0].find((c) => c.type === 'IHDR').data;
  parsed.forEach((chunks, i) => {
    if (!chunks.find((c) => c.type === 'IHDR').data.equals(ihdr)) {
      throw new Error(`frame ${i} differs in size or format from frame 0`);
    }
  });
  const out = [SIGNATURE, chunk('IHDR', ihdr)];
  const actl = Buffer.alloc(8);
  actl.writeUInt32BE(frames.length, 0);  // frames; plays 0: forever
  out.push(chunk('acTL', actl));
  let sequence = 0;
  parsed.forEach((chunks, i) => {
    const fctl = Buffer.alloc(26);
    fctl.writeUInt32BE(sequence++, 0);
    ihdr.copy(fctl, 4, 0, 8);  // width, height; offsets 0
    fctl.writeUInt16BE(Math.round(delayMs), 20);
    fctl.writeUInt16BE(1000, 22);  // delay in milliseconds; dispose and blend 0
    out.push(chunk('fcTL', fctl));
    for (const c of chunks.filter((k) => k.type === 'IDAT')) {
      if (i === 0) {
        out.push(chunk('IDAT', c.data));
      } else {
        const seq = Buffer.alloc(4);
        seq.writeUInt32BE(sequence++, 0);
        out.push(chunk('fdAT', Buffer.concat([seq, c.data])));
      }
    }
  });
  out.push(chunk('IEND', Buffer.alloc(0)));
  return Buffer.concat(out);
}
