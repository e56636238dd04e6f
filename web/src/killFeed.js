// The kill feed: the last few knockouts, "<shooter> knocked out avatar N", each fading after a
// few seconds. Plain DOM (index.html's #killfeed), changed on knockouts only.

/** Knockouts shown at once (the oldest goes first). */
export const KILL_FEED_SIZE = 5;
/** Seconds a line stays fully visible, then seconds it takes to fade out. */
export const KILL_FEED_SHOW_S = 5;
export const KILL_FEED_FADE_S = 1;

/** Who fired, for the feed: the player's name, 'launcher' for the room's (0), else 'player N'. */
export function shooterName(by, players) {
  if (by === 0) return 'launcher';
  return players.get(by)?.name ?? `player ${by}`;
}

/** The feed's line for avatar `avatar` knocked out by player `by`. */
export function knockoutText(by, avatar, players) {
  return `${shooterName(by, players)} knocked out avatar ${avatar}`;
}

/**
 * The kill feed element: a list whose items carry data-avatar and data-by; an item gets the
 * class 'fading' after KILL_FEED_SHOW_S and leaves KILL_FEED_FADE_S later.
 */
export class KillFeed {
  /** @param {HTMLOListElement} list */
  constructor(list) {
    this.m_list = list;
    /** Knockouts shown since the page opened. */
    this.shown = 0;
  }

  /** Adds a knockout {avatar, by}, naming the shooter from `players` (by id). */
  add(knockout, players) {
    const item = document.createElement('li');
    item.dataset.avatar = String(knockout.avatar);
    item.dataset.by = String(knockout.by);
    item.textContent = knockoutText(knockout.by, knockout.avatar, players);
    this.m_list.appendChild(item);
    while (this.m_list.children.length > KILL_FEED_SIZE) this.m_list.firstElementChild.remove();
    ++this.shown;
    setTimeout(() => {
      item.classList.add('fading');
      setTimeout(() => item.remove(), KILL_FEED_FADE_S * 1000);
    }, KILL_FEED_SHOW_S * 1000);
  }
}
