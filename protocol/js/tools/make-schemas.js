// Writes protocol/schemas/<type>.schema.json (JSON Schema draft-07) for every JSON message from
// the field lists of messages.js, so the schemas and the codecs cannot drift apart. The checks
// that span several fields (README.md, "Cross-field rules") are noted in each "$comment".
// Run: node protocol/js/tools/make-schemas.js
import { writeFileSync } from 'node:fs';
import { CLIENT_MESSAGES, SERVER_MESSAGES } from '../messages.js';

const PATTERNS = {
  text: '^[^\\u0000-\\u001f\\u007f]*$',
  ident: '^[A-Za-z0-9_.-]*$',
  code: '^[a-z0-9_]*$',
  token: '^[!-~]*$',
};
const CROSS_FIELD = {
  hello: 'role "operator" requires "token".',
  welcome: 'bmin[i] < bmax[i] on every axis.',
  events: 'end[i]: how "hit" requires a, part and dmg; other outcomes allow none of them. rnd and rend come together.',
  keyframe: 'part and parts come together, part < parts. rnd and rend come together.',
  tree: 'n[0] is the root (parent -1); every other parent precedes its node; the nodes number at most total; best runs from node 0 down parent links.',
};

const integer = (lo, hi) => ({ type: 'integer', minimum: lo, maximum: hi });

function fieldSchema(f) {
  switch (f.kind) {
    case 'int':
    case 'fixed': return integer(f.lo, f.hi);
    case 'vec': return { type: 'array', items: integer(f.lo, f.hi), minItems: f.n, maxItems: f.n };
    case 'flag': return integer(0, 1);
    case 'str': return { type: 'string', minLength: f.rule.min, maxLength: f.rule.max, pattern: PATTERNS[f.rule.charset] };
    case 'name': return { type: 'string', enum: f.names };
    case 'intList': return { type: 'array', items: integer(f.lo, f.hi), maxItems: f.max };
    case 'versions': return { oneOf: [integer(1, 65535), { type: 'array', items: integer(1, 65535), minItems: 1, maxItems: 16 }] };
    case 'list': return { type: 'array', items: f.tuple ? tupleSchema(f.of) : objectSchema(f.of), maxItems: f.max };
    default: throw new Error(f.kind);
  }
}

const optional = (f) => f.optional || f.kind === 'list' || f.kind === 'intList';

function objectSchema(fields, extra = {}) {
  const properties = { ...extra };
  for (const f of fields) properties[f.w] = { description: f.m, ...fieldSchema(f) };
  const required = [...Object.keys(extra), ...fields.filter((f) => !optional(f)).map((f) => f.w)];
  return { type: 'object', required, properties, additionalProperties: false };
}

function tupleSchema(fields) {
  return {
    type: 'array',
    items: fields.map((f) => ({ description: f.m, ...fieldSchema(f) })),
    minItems: fields.filter((f) => !optional(f)).length,
    maxItems: fields.length,
    additionalItems: false,
  };
}

for (const [direction, table] of [['client to server', CLIENT_MESSAGES], ['server to client', SERVER_MESSAGES]]) {
  for (const [type, fields] of Object.entries(table)) {
    const schema = {
      $schema: 'http://json-schema.org/draft-07/schema#',
      $id: `https://feint.invalid/protocol/v1/${type}.schema.json`,
      title: `${type} (${direction}, protocol version 1)`,
      ...(CROSS_FIELD[type] ? { $comment: `Cross-field rules checked by the decoders: ${CROSS_FIELD[type]}` } : {}),
      ...objectSchema(fields, { type: { const: type } }),
    };
    writeFileSync(new URL(`../../schemas/${type}.schema.json`, import.meta.url), `${JSON.stringify(schema, null, 2)}\n`);
  }
}
console.log('schemas written');
