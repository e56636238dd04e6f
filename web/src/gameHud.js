// The game's part of the HUD (protocol 4): the scoreboard, the kill feed and the round timer,
// fed by the room state's events ('scores', 'players', 'knockout', 'round') and the room clock.

import { KillFeed } from './killFeed.js';
import { RoundTimer } from './roundTimer.js';
import { Scoreboard, scoreRows } from './scoreboard.js';

const $ = (id) => document.getElementById(id);
const TIMER_INTERVAL_MS = 200;  // the round timer's text is whole seconds

/** The scoreboard, kill feed and round timer of one room view (elements of index.html). */
export class GameHud {
  /**
   * @param {import('./room.js').RoomState} room the room state
   * @param {{player: () => number, serverMs: () => number}} clock our player id and the room
   *   clock now (milliseconds)
   */
  constructor(room, { player, serverMs }) {
    this.m_room = room;
    this.m_player = player;
    this.m_serverMs = serverMs;
    this.scoreboard = new Scoreboard($('scoreboard'));
    this.killFeed = new KillFeed($('killfeed'));
    this.roundTimer = new RoundTimer($('round-timer'));
    const scores = () => this.showScores();
    room.addEventListener('scores', scores);
    room.addEventListener('players', scores);
    room.addEventListener('knockout', (e) => this.killFeed.add(e.detail, room.players));
    room.addEventListener('round', () => this.showRound());
    setInterval(() => this.showRound(), TIMER_INTERVAL_MS);
    this.showScores();
    this.showRound();
  }

  /** Redraws the scoreboard from the room's scores. */
  showScores() {
    this.scoreboard.show(scoreRows(this.m_room.scores, this.m_room.players), this.m_player());
  }

  /** Redraws the round timer. */
  showRound() {
    this.roundTimer.show(this.m_room.round, this.m_serverMs());
  }
}
