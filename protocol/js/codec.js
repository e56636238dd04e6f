// The JSON codec of the Feint protocol (protocol/README.md): decodes and validates text frames
// into their meaning (snake_case names, SI units, every list present) and encodes meanings as
// text frames. Mirrors the C++ codec (protocol/cpp/); both pass protocol/vectors/.

import { Failure, fail } from './failure.js';
import { CLIENT_MESSAGES, SERVER_MESSAGES } from './messages.js';

/** Default frame limits (bytes, nesting) for each direction. */
export const CLIENT_LIMITS = Object.freeze({ maxFrameBytes: 4096, maxNesting: 16 });
export const SERVER_LIMITS = Object.freeze({ maxFrameBytes: 1 << 20, maxNesting: 16 });

/** The protocol versions this codec speaks, newest first. */
export const SUPPORTED_VERSIONS = Object.freeze([7, 6, 5, 4, 3, 2, 1]);

/** The highest version in both lists, or null. */
export function negotiateVersion(offered, supported = SUPPORTED_VERSIONS) {
  let best = null;
  for (const v of offered) if (supported.includes(v) && (best === null || v > best)) best = v;
  return best;
}


/** Byte length of a string in UTF-8, without allocating. */
export function utf8Length(text) {
  let bytes = 0;
  for (let i = 0; i < text.length; ++i) {
    const c = text.charCodeAt(i);
    if (c < 0x80) bytes += 1;
    else if (c < 0x800) bytes += 2;
    else if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length &&
             (text.charCodeAt(i + 1) & 0xfc00) === 0xdc00) {
      bytes += 4;
      ++i;
    } else bytes += 3;
  }
  return bytes;
}

function nestingDepth(text, limit) {
  let depth = 0;
  let deepest = 0;
  let inString = false;
  for (let i = 0; i < text.length; ++i) {
    const c = text[i];
    if (inString) {
      if (c === '\\') ++i;
      else if (c === '"') inString = false;
    } else if (c === '"') inString = true;
    else if (c === '[' || c === '{') {
      deepest = Math.max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if ((c === ']' || c === '}') && depth > 0) --depth;
  }
  return deepest;
}

const LONE_SURROGATE = /[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/;

function parseStrict(text) {
  // JSON.parse takes what the C++ parser refuses: numbers that overflow to Infinity and lone
  // UTF-16 surrogates. Both are malformed JSON here, as there.
  return JSON.parse(text, (key, value) => {
    if (typeof value === 'number' && !Number.isFinite(value)) throw new SyntaxError('overflow');
    if (typeof value === 'string' && LONE_SURROGATE.test(value)) throw new SyntaxError('surrogate');
    if (LONE_SURROGATE.test(key)) throw new SyntaxError('surrogate');
    return value;
  });
}

const isObject = (v) => typeof v === 'object' && v !== null && !Array.isArray(v);
const rangeText = (lo, hi) => `must be an integer in [${lo}, ${hi}]`;

function readInteger(v, path, lo, hi) {
  if (typeof v !== 'number' || !Number.isInteger(v)) fail('wrong_type', 'expected an integer', path);
  if (v < lo || v > hi) fail('out_of_range', rangeText(lo, hi), path);
  return v === 0 ? 0 : v;  // no -0
}

function allowed(charset, text) {
  for (let i = 0; i < text.length; ++i) {
    const c = text.charCodeAt(i);
    switch (charset) {
      case 'text': if (c < 0x20 || c === 0x7f) return false; break;
      case 'ident': if (!/[A-Za-z0-9_.-]/.test(text[i])) return false; break;
      case 'code': if (!/[a-z0-9_]/.test(text[i])) return false; break;
      case 'token': if (c <= 0x20 || c >= 0x7f) return false; break;
      default: return false;
    }
  }
  return true;
}

function readString(v, path, rule) {
  if (typeof v !== 'string') fail('wrong_type', 'expected a string', path);
  const bytes = utf8Length(v);
  if (bytes < rule.min || bytes > rule.max) {
    fail('out_of_range', `length must be ${rule.min}..${rule.max} bytes`, path);
  }
  if (!allowed(rule.charset, v)) fail('bad_value', 'character not allowed here', path);
  return v;
}

function readName(v, path, names) {
  if (typeof v !== 'string') fail('wrong_type', 'expected a string', path);
  if (!names.includes(v)) fail('bad_value', 'not one of the allowed names', path);
  return v;
}

function checkArray(v, path, max) {
  if (!Array.isArray(v)) fail('wrong_type', 'expected an array', path);
  if (v.length > max) fail('out_of_range', `more than ${max} elements`, path);
}

function readField(f, v, path) {
  switch (f.kind) {
    case 'int': return readInteger(v, path, f.lo, f.hi);
    case 'fixed': return readInteger(v, path, f.lo, f.hi) / f.scale;
    case 'vec': {
      if (!Array.isArray(v)) fail('wrong_type', `expected an array of ${f.n} numbers`, path);
      if (v.length !== f.n) fail('out_of_range', `expected exactly ${f.n} numbers`, path);
      return v.map((c, i) => readInteger(c, `${path}/${i}`, f.lo, f.hi) / f.scale);
    }
    case 'flag': return readInteger(v, path, 0, 1) === 1;
    case 'str': return readString(v, path, f.rule);
    case 'name': return readName(v, path, f.names);
    case 'intList':
      checkArray(v, path, f.max);
      return v.map((c, i) => readInteger(c, `${path}/${i}`, f.lo, f.hi));
    case 'versions':
      if (Array.isArray(v)) {
        if (v.length === 0) fail('out_of_range', 'expected at least one version', path);
        checkArray(v, path, 16);
        return v.map((c, i) => readInteger(c, `${path}/${i}`, 1, 65535));
      }
      return [readInteger(v, path, 1, 65535)];
    case 'list':
      checkArray(v, path, f.max);
      return v.map((element, i) => {
        const elementPath = `${path}/${i}`;
        if (f.tuple ? !Array.isArray(element) : !isObject(element)) {
          fail('wrong_type', f.tuple ? 'expected an array' : 'expected an object', elementPath);
        }
        return readFields(f.of, element, elementPath, f.tuple);
      });
    default: throw new Error(`unknown field kind ${f.kind}`);
  }
}

const isList = (f) => f.kind === 'list' || f.kind === 'intList';

function readFields(fields, container, path, tuple, consumed = []) {
  const out = {};
  fields.forEach((f, index) => {
    const key = tuple ? index : f.w;
    const fieldPath = `${path}/${key}`;
    const present = tuple ? index < container.length : Object.hasOwn(container, key);
    if (!tuple) consumed.push(key);
    if (!present) {
      if (isList(f)) out[f.m] = [];
      else if (!f.optional) fail('missing_field', 'missing required field', fieldPath);
      return;
    }
    out[f.m] = readField(f, container[key], fieldPath);
  });
  if (tuple) {
    if (container.length > fields.length) {
      fail('unknown_field', 'tuple has more elements than its layout', `${path}/${fields.length}`);
    }
  } else {
    const unknown = Object.keys(container).filter((k) => !consumed.includes(k)).sort();
    if (unknown.length > 0) fail('unknown_field', `unknown field '${unknown[0]}'`, `${path}/${unknown[0]}`);
  }
  return out;
}

// A round's number and end come together (events and keyframes).
function roundCheck(m) {
  if ((m.round === undefined) !== (m.round_end_ms === undefined)) {
    fail('missing_field', 'a round gives both rnd and rend', m.round === undefined ? '/rnd' : '/rend');
  }
}

// Checks that need more than one field at a time (wire paths), as in the C++ codec.
const SEMANTIC = {
  hello(m) {
    if (m.role === 'operator' && m.token === undefined) {
      fail('missing_field', 'the operator role needs a token', '/token');
    }
  },
  welcome(m) {
    for (let axis = 0; axis < 3; ++axis) {
      if (!(m.bounds_min_m[axis] < m.bounds_max_m[axis])) {
        fail('bad_value', 'bounds must have min < max on every axis', `/bmax/${axis}`);
      }
    }
  },
  events(m) {
    m.ended.forEach((e, i) => {
      if (e.outcome === 'hit') {
        if (e.avatar === undefined) fail('missing_field', 'a hit names the avatar', `/end/${i}/a`);
        if (e.part === undefined) fail('missing_field', 'a hit names the body part', `/end/${i}/part`);
        if (e.damage === undefined) fail('missing_field', 'a hit gives the damage', `/end/${i}/dmg`);
      } else {
        const extra = e.avatar !== undefined ? 'a' : e.part !== undefined ? 'part'
          : e.damage !== undefined ? 'dmg' : null;
        if (extra) fail('bad_value', 'only a hit has an avatar, part and damage', `/end/${i}/${extra}`);
      }
    });
    roundCheck(m);
  },
  keyframe(m) {
    if ((m.part === undefined) !== (m.parts === undefined)) {
      fail('missing_field', 'a split keyframe gives both part and parts', m.part === undefined ? '/part' : '/parts');
    }
    if (m.part !== undefined && m.part >= m.parts) fail('bad_value', 'part must be less than parts', '/part');
    roundCheck(m);
  },
  tree(m) {
    if (m.nodes.length > m.total_nodes) fail('bad_value', 'more nodes than total_nodes', '/total');
    m.nodes.forEach((n, i) => {
      const ok = i === 0 ? n.parent === -1 : n.parent >= 0 && n.parent < i;
      if (!ok) {
        fail('bad_value', i === 0 ? 'the first node is the root (parent -1)'
          : "a node's parent must come before it", `/n/${i}/0`);
      }
    });
    m.best_path.forEach((node, k) => {
      let ok = node < m.nodes.length;
      if (ok) ok = k === 0 ? node === 0 : m.nodes[node].parent === m.best_path[k - 1];
      if (!ok) fail('bad_value', 'the best path must run from the root down the tree', `/best/${k}`);
    });
  },
};

function decodeWith(table, text, limits) {
  try {
    if (typeof text !== 'string') fail('malformed_json', 'a text frame is a string', '');
    const bytes = utf8Length(text);
    if (bytes > limits.maxFrameBytes) {
      fail('frame_too_large', `frame of ${bytes} bytes exceeds ${limits.maxFrameBytes}`, '');
    }
    if (nestingDepth(text, limits.maxNesting) > limits.maxNesting) {
      fail('too_deep', `nesting deeper than ${limits.maxNesting}`, '');
    }
    let doc;
    try {
      doc = parseStrict(text);
    } catch {
      fail('malformed_json', 'the frame is not valid JSON', '');
    }
    if (!isObject(doc)) fail('not_an_object', 'a message is a JSON object', '');
    if (!Object.hasOwn(doc, 'type')) fail('missing_field', 'missing required field', '/type');
    if (typeof doc.type !== 'string') fail('wrong_type', 'expected a string', '/type');
    const fields = Object.hasOwn(table, doc.type) ? table[doc.type] : null;
    if (!fields) fail('unknown_type', `unknown message type '${doc.type}'`, '/type');
    const message = { type: doc.type, ...readFields(fields, doc, '', false, ['type']) };
    if (SEMANTIC[doc.type]) SEMANTIC[doc.type](message);
    return { ok: true, message };
  } catch (e) {
    if (e instanceof Failure) return { ok: false, error: e.error };
    return { ok: false, error: { code: 'internal', message: `decoder failure: ${e.message}`, field: '' } };
  }
}

/** Decodes a client-to-server text frame: {ok: true, message} or {ok: false, error}. */
export function decodeClientMessage(text, limits = CLIENT_LIMITS) {
  return decodeWith(CLIENT_MESSAGES, text, limits);
}

/** Decodes a server-to-client text frame: {ok: true, message} or {ok: false, error}. */
export function decodeServerMessage(text, limits = SERVER_LIMITS) {
  return decodeWith(SERVER_MESSAGES, text, limits);
}

// Rounds half away from zero, as C++ std::round does.
const roundAway = (x) => (x < 0 ? -Math.round(-x) : Math.round(x));

function toWireInteger(value, scale, lo, hi) {
  let q = Number.isNaN(value) || typeof value !== 'number' ? 0 : roundAway(value * scale);
  q = Math.min(hi, Math.max(lo, q));
  return q === 0 ? 0 : q;
}

function writeField(f, v) {
  switch (f.kind) {
    case 'int': return toWireInteger(v, 1, f.lo, f.hi);
    case 'fixed': return toWireInteger(v, f.scale, f.lo, f.hi);
    case 'vec': return Array.from({ length: f.n }, (_, i) => toWireInteger(v[i], f.scale, f.lo, f.hi));
    case 'flag': return v ? 1 : 0;
    case 'str':
    case 'name': return String(v);
    case 'intList': return v.map((c) => toWireInteger(c, 1, f.lo, f.hi));
    case 'versions': return v.length === 1 ? v[0] : [...v];
    case 'list': return v.map((element) => writeFields(f.of, element, f.tuple));
    default: throw new Error(`unknown field kind ${f.kind}`);
  }
}

function writeFields(fields, meaning, tuple) {
  const out = tuple ? [] : {};
  for (const f of fields) {
    const v = meaning[f.m];
    if (v === undefined || v === null) continue;
    if (isList(f) && v.length === 0) continue;
    if (tuple) out.push(writeField(f, v));
    else out[f.w] = writeField(f, v);
  }
  return out;
}

/**
 * Encodes a message given by its meaning ({type, ...snake_case fields in SI units}) as a text
 * frame. Values are rounded to the wire's resolution and clamped to its ranges.
 */
export function encode(message) {
  const fields = CLIENT_MESSAGES[message.type] ?? SERVER_MESSAGES[message.type];
  if (!fields) throw new Error(`unknown message type '${message.type}'`);
  return JSON.stringify({ type: message.type, ...writeFields(fields, message, false) });
}
