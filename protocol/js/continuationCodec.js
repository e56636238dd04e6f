// Binary continuation frames (protocol/README.md, "Segment continuations (version 3)"): encode
// and decode, with the same layout and validation, in the same order, as the C++ codec
// (protocol/cpp/src/ContinuationCodec.cpp).

import { BinaryFrameKind, headerRefusal, pushHeader } from './frameHeader.js';
import { asBytes, readVarint, unzigzag, writeVarint, zigzag } from './varint.js';

/** Bytes of a continuation frame's fixed header (magic, kind, format, flags, time). */
export const CONTINUATION_HEADER_BYTES = 8;
const VERSION = 1;
const MAX_CLIP = 65535;
const MAX_AVATAR = 65535;
const MAX_OFFSET_MS = 600000;

const error = (code, message, field) => ({ ok: false, error: { code, message, field } });
const HEADER_RULES = {
  kind: BinaryFrameKind.CONTINUATIONS,
  format: VERSION,
  minBytes: CONTINUATION_HEADER_BYTES + 1,
  tooShort: 'shorter than the continuation header',
  otherKind: 'not a continuation frame',
  otherFormat: 'continuation frame of another format version',
};
const path = (i, field) => `/continuations/${i}/${field}`;


/**
 * Decodes a continuation frame (ArrayBuffer, typed array or DataView) into its meaning:
 * {ok: true, value: {time_ms, continuations: [{avatar, clip, start_offset_ms}]}} or
 * {ok: false, error: {code, message, field}}. Never throws.
 */
export function decodeContinuations(data, maxFrameBytes = 1 << 20) {
  const bytes = asBytes(data);
  const refused = headerRefusal(bytes, maxFrameBytes, HEADER_RULES);
  if (refused) return { ok: false, error: refused };
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const frame = { time_ms: view.getUint32(4, true), continuations: [] };
  const reader = { at: CONTINUATION_HEADER_BYTES };
  const count = readVarint(bytes, reader);
  if (count === null) return error('bad_binary', 'the count is not a varint', '/continuations');
  // Every record takes 3 bytes at least: a count beyond what is left cannot be right.
  if (count > Math.floor((bytes.length - reader.at) / 3)) {
    return error('bad_binary', `length does not match ${count} continuations`, '/continuations');
  }
  let avatar = 0;
  for (let i = 0; i < count; ++i) {
    const delta = readVarint(bytes, reader);
    if (delta === null) return error('bad_binary', 'not a varint', path(i, 'avatar'));
    if (delta > MAX_AVATAR - avatar) return error('out_of_range', 'avatar id above 65535', path(i, 'avatar'));
    const clip = readVarint(bytes, reader);
    if (clip === null) return error('bad_binary', 'not a varint', path(i, 'clip'));
    if (clip > MAX_CLIP) return error('out_of_range', 'clip id above 65535', path(i, 'clip'));
    const offset = readVarint(bytes, reader);
    if (offset === null) return error('bad_binary', 'not a varint', path(i, 'start_offset_ms'));
    const dt = unzigzag(offset);
    if (dt < -MAX_OFFSET_MS || dt > MAX_OFFSET_MS) {
      return error('out_of_range', 'start offset beyond ±600000 ms', path(i, 'start_offset_ms'));
    }
    avatar += delta;
    if (i > 0 && delta === 0 && dt <= frame.continuations[i - 1].start_offset_ms) {
      return error('bad_value', "an avatar's continuations must start in order", path(i, 'start_offset_ms'));
    }
    frame.continuations.push({ avatar, clip, start_offset_ms: dt });
  }
  if (reader.at !== bytes.length) {
    return error('bad_binary', 'bytes after the last continuation', '/continuations');
  }
  return { ok: true, value: frame };
}

/**
 * Encodes a frame's meaning (see decodeContinuations) as a continuation frame (Uint8Array). Its
 * continuations must be in the frame's order (by avatar, then start), as decodeContinuations
 * gives them.
 */
export function encodeContinuations(frame) {
  const out = [];
  pushHeader(out, BinaryFrameKind.CONTINUATIONS, VERSION, 0, frame.time_ms);
  writeVarint(out, frame.continuations.length);
  let avatar = 0;
  for (const c of frame.continuations) {
    writeVarint(out, c.avatar - avatar);
    avatar = c.avatar;
    writeVarint(out, c.clip);
    writeVarint(out, zigzag(c.start_offset_ms));
  }
  return Uint8Array.from(out);
}
