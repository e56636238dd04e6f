// The game's HUD rules without a page: the scoreboard's rows and ranking (src/scoreboard.js),
// the kill feed's text (src/killFeed.js), the round timer (src/roundTimer.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { accuracyText, scoreRows } from '../../src/scoreboard.js';
import { knockoutText, shooterName } from '../../src/killFeed.js';
import { clockText, roundSecondsLeft } from '../../src/roundTimer.js';

const players = new Map([[1, { id: 1, role: 'shooter', name: 'Ada' }], [2, { id: 2, role: 'bot', name: 'bot-0' }],
  [3, { id: 3, role: 'shooter', name: 'Cy' }]]);
const score = (player, shots, hits, knockouts) => ({ player, shots, hits, knockouts });

test('the scoreboard ranks by knockouts, then hits, names the players and gives hits / shots', () => {
  const scores = new Map([
    [1, score(1, 10, 4, 1)],
    [2, score(2, 20, 9, 1)],
    [3, score(3, 4, 4, 2)],
    [7, score(7, 2, 0, 0)],  // a player the room no longer lists
  ]);
  const rows = scoreRows(scores, players);
  assert.deepEqual(rows.map((r) => r.name), ['Cy', 'bot-0', 'Ada', 'player 7']);
  assert.deepEqual(rows[1], { player: 2, name: 'bot-0', shots: 20, hits: 9, knockouts: 1, accuracy: 0.45 });
  // Equal knockouts and hits: the better aim (fewer shots), then the lower id.
  const tied = scoreRows(new Map([[3, score(3, 9, 2, 0)], [1, score(1, 5, 2, 0)], [2, score(2, 5, 2, 0)]]), players);
  assert.deepEqual(tied.map((r) => r.player), [1, 2, 3]);
});

test('accuracy is a whole percentage of hits over shots, - before a shot', () => {
  assert.equal(accuracyText(0, 0), '-');
  assert.equal(accuracyText(1, 3), '33%');
  assert.equal(accuracyText(2, 3), '67%');
  assert.equal(accuracyText(5, 5), '100%');
});

test('the kill feed names the shooter, or the launcher for player 0', () => {
  assert.equal(knockoutText(1, 4, players), 'Ada knocked out avatar 4');
  assert.equal(knockoutText(0, 12, players), 'launcher knocked out avatar 12');
  assert.equal(shooterName(9, players), 'player 9');
});

test('the round timer counts down to 0:00 from the round end on the room clock, whole seconds rounded up', () => {
  const round = { round: 3, end_ms: 90000 };
  assert.equal(roundSecondsLeft(round, 30000), 60);
  assert.equal(roundSecondsLeft(round, 95000), 0);
  // A clock estimate behind the server's shows no more than the round's length.
  assert.equal(roundSecondsLeft({ ...round, start_ms: 60000 }, 59980), 30);
  assert.equal(roundSecondsLeft({ ...round, start_ms: 60000 }, 60500), 29.5);
  assert.equal(clockText(60), '1:00');
  assert.equal(clockText(59.2), '1:00');
  assert.equal(clockText(59), '0:59');
  assert.equal(clockText(0.01), '0:01');
  assert.equal(clockText(0), '0:00');
  assert.equal(clockText(754), '12:34');
});
