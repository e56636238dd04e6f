// The binary frames' common header (the tables of protocol/README.md's pose snapshots,
// continuations, rocket events and predicted poses): the magic 'F', the frame's kind, the kind's
// format version, a byte of flags, then the frame's time (u32 ms, little-endian). Written and
// checked here for every codec, in the order of the C++ codecs' protocol/cpp/src/FrameHeader.h.

import { asBytes } from './varint.js';

export const MAGIC = 0x46;
/** The kind byte (offset 1) of each Feint binary frame. */
export const BinaryFrameKind = Object.freeze({ POSE: 1, CONTINUATIONS: 2, ROCKETS: 3 });
/** Bytes of the header: magic, kind, format, flags, time. */
export const HEADER_BYTES = 8;

/**
 * The kind byte of a Feint binary frame (ArrayBuffer, typed array or DataView): 1 for pose
 * snapshots (sampled or predicted), 2 for continuations, 3 for rocket events (BinaryFrameKind),
 * any other byte as it is; -1 when it is not a Feint frame (shorter than 2 bytes or another
 * magic).
 */
export function binaryFrameKind(data) {
  const bytes = asBytes(data);
  return bytes.length < 2 || bytes[0] !== MAGIC ? -1 : bytes[1];
}

/** Appends the header of a frame of `kind` and `format` with `flags` at `timeMs` to `out`. */
export function pushHeader(out, kind, format, flags, timeMs) {
  out.push(MAGIC, kind, format, flags);
  const time = timeMs >>> 0;
  for (let i = 0; i < 4; ++i) out.push((time >>> (8 * i)) & 0xff);
}

/**
 * Why a frame's size or header does not do for a kind's `rules` ({kind, format, flags: the
 * flag bits it defines, minBytes: its shortest frame, tooShort, otherKind, otherFormat,
 * otherFlags: the refusals' messages}), as {code, message, field}; null when they do.
 */
export function headerRefusal(bytes, maxFrameBytes, rules) {
  const refusal = (code, message, field) => ({ code, message, field });
  if (bytes.length > maxFrameBytes) {
    return refusal('frame_too_large', `frame of ${bytes.length} bytes exceeds ${maxFrameBytes}`, '');
  }
  if (bytes.length < Math.max(rules.minBytes, HEADER_BYTES)) return refusal('bad_binary', rules.tooShort, '');
  if (bytes[0] !== MAGIC) return refusal('bad_binary', 'not a Feint binary frame', '/magic');
  if (bytes[1] !== rules.kind) return refusal('bad_binary', rules.otherKind, '/kind');
  if (bytes[2] !== rules.format) return refusal('unsupported_version', rules.otherFormat, '/version');
  if ((bytes[3] & ~(rules.flags ?? 0)) !== 0) {
    return refusal('bad_value', rules.otherFlags ?? 'flags must be 0', '/flags');
  }
  return null;
}
