// The round timer: the time left in the round playing (protocol 4: the round's end `rend` on the
// room clock, read against the page's estimate of that clock), shown only in a room with rounds.

/**
 * Seconds left in `round` ({round, end_ms, start_ms?}) at room time serverMs (milliseconds): at
 * least 0, and no more than the round lasts when its start is known (the page's clock estimate
 * may run a little behind the server's).
 */
export function roundSecondsLeft(round, serverMs) {
  const left = round.end_ms - serverMs;
  const most = round.start_ms !== undefined ? round.end_ms - round.start_ms : Infinity;
  return Math.max(0, Math.min(left, most)) / 1000;
}

/** A time left as m:ss, rounded up to the whole second (0:00 only once it is over). */
export function clockText(seconds) {
  const whole = Math.max(0, Math.ceil(seconds - 1e-9));
  return `${Math.floor(whole / 60)}:${String(whole % 60).padStart(2, '0')}`;
}

/**
 * The timer element (index.html's #round-timer): "round N  m:ss", with data-round and data-left-s
 * (whole seconds left) for the tests; hidden when the room has no rounds.
 */
export class RoundTimer {
  /** @param {HTMLElement} element */
  constructor(element) {
    this.m_element = element;
  }

  /** Shows the round (or null: the room has none) at room time serverMs. */
  show(round, serverMs) {
    const e = this.m_element;
    e.hidden = round === null;
    if (round === null) return;
    const left = roundSecondsLeft(round, serverMs);
    const text = `round ${round.round}  ${clockText(left)}`;
    if (e.textContent !== text) e.textContent = text;
    e.dataset.round = String(round.round);
    e.dataset.leftS = String(Math.ceil(left - 1e-9));
  }
}
