// What the varint binary frames share (protocol/README.md, "Segment continuations (version 3)"
// and "Rocket events (version 5)"): their bytes, unsigned LEB128 varints and zigzag, read and
// written exactly as the C++ codecs do, so that both refuse the same frames.

/** The most bytes a varint takes (32 bits, 7 a byte). */
export const MAX_VARINT_BYTES = 5;

/** The bytes of a binary frame given as an ArrayBuffer, a typed array or a DataView. */
export const asBytes = (data) => (data instanceof ArrayBuffer ? new Uint8Array(data)
  : new Uint8Array(data.buffer, data.byteOffset, data.byteLength));

/** zigzag(v) = (v << 1) ^ (v >> 31) as an unsigned 32-bit value: 0, -1, 1, -2 become 0, 1, 2, 3. */
export const zigzag = (v) => ((v << 1) ^ (v >> 31)) >>> 0;

/** The signed value of a zigzag varint (the inverse of zigzag). */
export const unzigzag = (v) => (v >>> 1) ^ -(v & 1);

/**
 * Reads an unsigned LEB128 varint of at most 5 bytes and 32 bits, in its shortest form, at
 * reader.at (moved past it); null when the bytes are not one.
 */
export function readVarint(bytes, reader) {
  let value = 0;
  for (let i = 0; i < MAX_VARINT_BYTES; ++i) {
    if (reader.at >= bytes.length) return null;
    const byte = bytes[reader.at++];
    value += (byte & 0x7f) * 2 ** (7 * i);
    if ((byte & 0x80) === 0) {
      if (i > 0 && byte === 0) return null;  // a longer form than needed
      return value > 0xffffffff ? null : value;
    }
  }
  return null;
}

/** Appends value (taken as an unsigned 32-bit integer) to the byte array out as a varint. */
export function writeVarint(out, value) {
  let v = value >>> 0;
  while (v >= 0x80) {
    out.push((v & 0x7f) | 0x80);
    v >>>= 7;
  }
  out.push(v);
}
