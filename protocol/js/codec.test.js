// Runs the shared vectors (protocol/vectors/client.json, server.json) through the JS codec.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { decodeClientMessage, decodeServerMessage, encode, negotiateVersion } from './codec.js';

const load = (file) => JSON.parse(readFileSync(new URL(`../vectors/${file}`, import.meta.url), 'utf8'));

for (const [file, decode] of [['client.json', decodeClientMessage], ['server.json', decodeServerMessage]]) {
  for (const vector of load(file)) {
    test(`${file}: ${vector.name}`, () => {
      const result = decode(vector.encoded);
      if (vector.valid) {
        assert.equal(result.ok, true, JSON.stringify(result.error));
        assert.deepEqual(result.message, vector.decoded);
        const again = decode(encode(vector.decoded));
        assert.equal(again.ok, true, JSON.stringify(again.error));
        assert.deepEqual(again.message, vector.decoded);
      } else {
        assert.equal(result.ok, false, 'an invalid vector decoded');
        assert.equal(result.error.code, vector.error.code, result.error.message);
        assert.equal(result.error.field, vector.error.field);
      }
    });
  }
}

test('negotiateVersion picks the highest common version', () => {
  assert.equal(negotiateVersion([1]), 1);
  assert.equal(negotiateVersion([3, 1, 2], [1, 2]), 2);
  assert.equal(negotiateVersion([1, 2]), 2);
  assert.equal(negotiateVersion([1, 2, 3]), 3);
  assert.equal(negotiateVersion([1, 2, 3, 4]), 4);
  assert.equal(negotiateVersion([3, 4]), 4);
  assert.equal(negotiateVersion([4, 5]), 5);
  assert.equal(negotiateVersion([1, 2, 3, 4, 5]), 5);
  assert.equal(negotiateVersion([4, 5], [4, 3, 2, 1]), 4);
  assert.equal(negotiateVersion([5, 6]), 6);
  assert.equal(negotiateVersion([1, 2, 3, 4, 5, 6]), 6);
  assert.equal(negotiateVersion([6, 7]), 7);
  assert.equal(negotiateVersion([8, 9]), null);
});

// Seeded mutations of valid frames: the decoder answers, never throws, and whatever decodes
// re-encodes to the same meaning.
test('random mutations never throw', () => {
  let seed = 12345;
  const next = () => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return seed;
  };
  const alphabet = '{}[]":,0123456789-.eE truefalsnl\\u';
  const frames = [...load('client.json'), ...load('server.json')].filter((v) => v.valid).map((v) => v.encoded);
  let decoded = 0;
  for (let i = 0; i < 20000; ++i) {
    const chars = [...frames[next() % frames.length]];
    const edits = 1 + (next() % 4);
    for (let e = 0; e < edits; ++e) {
      const at = next() % (chars.length + 1);
      const op = next() % 3;
      const ch = alphabet[next() % alphabet.length];
      if (op === 0) chars.splice(at, 1);
      else if (op === 1) chars.splice(at, 0, ch);
      else chars[at] = ch;
    }
    const text = chars.join('');
    for (const decode of [decodeClientMessage, decodeServerMessage]) {
      const result = decode(text);
      assert.equal(typeof result.ok, 'boolean');
      if (result.ok) {
        ++decoded;
        assert.deepEqual(decode(encode(result.message)).message, result.message);
      } else {
        assert.notEqual(result.error.code, 'internal', result.error.message);
      }
    }
  }
  assert.ok(decoded > 0);
});
