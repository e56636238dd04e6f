// The scoreboard of the round (protocol 4): every player who fired, by name, with hits,
// knockouts and accuracy (hits / shots), ranked by knockouts, then hits. Plain DOM, redrawn when
// the scores or the players change, never per frame.

/** Rows shown at most (the best of the round). */
export const SCOREBOARD_ROWS = 8;

/** Accuracy as text: hits / shots as a whole percentage, '-' before the first shot. */
export function accuracyText(hits, shots) {
  return shots > 0 ? `${Math.round((100 * hits) / shots)}%` : '-';
}

/**
 * The scoreboard's rows from the room's scores (by player id) and players (for the names):
 * [{player, name, shots, hits, knockouts, accuracy}], ranked by knockouts, then hits, then fewer
 * shots (the better aim), then player id. A player the room no longer lists is 'player N'.
 */
export function scoreRows(scores, players) {
  const rows = [];
  for (const s of scores.values()) {
    rows.push({
      player: s.player,
      name: players.get(s.player)?.name ?? `player ${s.player}`,
      shots: s.shots,
      hits: s.hits,
      knockouts: s.knockouts,
      accuracy: s.shots > 0 ? s.hits / s.shots : 0,
    });
  }
  rows.sort((a, b) => b.knockouts - a.knockouts || b.hits - a.hits || a.shots - b.shots || a.player - b.player);
  return rows;
}

/**
 * The scoreboard element (a table, index.html's #scoreboard): a header row, then one row per
 * player with data-player, data-shots, data-hits and data-knockouts (the tests read them); our
 * own row has the class 'me'. Hidden while nobody has fired.
 */
export class Scoreboard {
  /** @param {HTMLTableElement} table */
  constructor(table) {
    this.m_table = table;
    this.m_body = table.tBodies[0] ?? table.createTBody();
  }

  /** Shows the rows (scoreRows), the best SCOREBOARD_ROWS of them; `me` is our player id. */
  show(rows, me) {
    this.m_table.hidden = rows.length === 0;
    this.m_table.dataset.players = String(rows.length);
    const body = this.m_body;
    body.replaceChildren();
    for (const r of rows.slice(0, SCOREBOARD_ROWS)) {
      const tr = body.insertRow();
      tr.dataset.player = String(r.player);
      tr.dataset.shots = String(r.shots);
      tr.dataset.hits = String(r.hits);
      tr.dataset.knockouts = String(r.knockouts);
      if (r.player === me) tr.className = 'me';
      for (const text of [r.name, String(r.hits), String(r.knockouts), accuracyText(r.hits, r.shots)]) {
        tr.insertCell().textContent = text;
      }
    }
  }
}
