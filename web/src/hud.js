// The heads-up display: connection state and banner, ping, tick rate, avatars, players, the
// shooter's crosshair, hit markers and hit rate, the pilot's command, the tree counters and the
// followed avatar's neighbours (the game's scoreboard, kill feed and round timer are
// gameHud.js). Plain DOM, updated a few times per second (text) or on events (markers), not per
// frame.

const $ = (id) => document.getElementById(id);

/** The hit rate text: hits / rockets that ended, as a percentage. */
export function hitRateText(hits, ended) {
  return ended > 0 ? `${((100 * hits) / ended).toFixed(0)}% (${hits}/${ended})` : '-';
}

/** The tree panel's neighbours line: neighbours drawn, and how far ahead their boxes go. */
export function neighboursText(count, horizonS) {
  return `neighbours ${count} (boxes to ${horizonS.toFixed(1)} s)`;
}

/** The HUD of the page (elements of index.html). */
export class Hud {
  constructor() {
    this.m_fields = {
      state: $('hud-state'), ping: $('hud-ping'), tick: $('hud-tick'), avatars: $('hud-avatars'),
      players: $('hud-players'), role: $('hud-role'), extra: $('hud-extra'), fps: $('hud-fps'),
    };
    this.m_banner = $('banner');
    this.m_crosshair = $('crosshair');
    this.m_marker = $('hitmarker');
    this.m_tree = $('tree-panel');
    this.m_markerTimer = null;
    /** Hit markers flashed, by kind. */
    this.markers = { hit: 0, ko: 0 };
  }

  /** Shows the connection state; anything but joined raises the banner. */
  connection(state, detail) {
    this.m_fields.state.textContent = state;
    this.m_fields.state.dataset.state = state;
    if (state === 'joined') {
      this.m_banner.hidden = true;
    } else if (state === 'reconnecting' || state === 'refused') {
      this.m_banner.hidden = false;
      this.m_banner.textContent = state === 'refused'
        ? `Refused by the server: ${detail}`
        : `Connection lost, reconnecting... ${detail}`;
    }
  }

  /** The periodic figures. */
  figures({ ping_ms, tick_hz, avatars, players, fps }) {
    this.m_fields.ping.textContent = Number.isFinite(ping_ms) ? `${ping_ms.toFixed(0)} ms` : '-';
    this.m_fields.tick.textContent = tick_hz ? `${tick_hz} Hz` : '-';
    this.m_fields.avatars.textContent = String(avatars);
    this.m_fields.players.textContent = String(players);
    this.m_fields.fps.textContent = fps ? fps.toFixed(0) : '-';
  }

  /** The role line and the role's own line (hits, command, followed avatar). */
  role(text, extra) {
    this.m_fields.role.textContent = text;
    this.m_fields.extra.textContent = extra;
  }

  /** Shows or hides the crosshair (shooter only). */
  crosshair(visible) {
    this.m_crosshair.hidden = !visible;
  }

  /**
   * Flashes the hit marker: 'hit' (one of our rockets hit) or 'ko' (it knocked the avatar out:
   * a larger, yellow mark).
   */
  hitMarker(kind = 'hit') {
    ++this.markers[kind];
    this.m_marker.dataset.kind = kind;
    this.m_marker.classList.toggle('ko', kind === 'ko');
    this.m_marker.hidden = false;
    this.m_marker.classList.remove('flash');
    void this.m_marker.offsetWidth;  // restart the animation
    this.m_marker.classList.add('flash');
    clearTimeout(this.m_markerTimer);
    this.m_markerTimer = setTimeout(() => {
      this.m_marker.hidden = true;
    }, 400);
  }

  /**
   * The tree counters (or null to hide the panel), and when given the neighbours' boxes drawn
   * ({count, horizon_s}: a NeighbourOverlay).
   */
  tree(avatar, counters, neighbours = null) {
    if (!counters) {
      this.m_tree.hidden = true;
      return;
    }
    this.m_tree.hidden = false;
    this.m_tree.textContent =
      `motion tree of avatar #${avatar}\n` +
      `nodes in the tree: ${counters.total_nodes}\n` +
      `nodes shown: ${counters.nodes_shown} (dead: ${counters.dead_shown})\n` +
      `best path: depth ${counters.best_depth}, ${counters.best_horizon_s.toFixed(2)} s ahead\n` +
      `priority: ${counters.priority_min.toFixed(2)} .. ${counters.priority_max.toFixed(2)}\n` +
      `last commit: ${counters.last_remaining ?? '?'} kept, ${counters.last_deleted ?? '?'} deleted, ` +
      `${counters.last_expansions ?? '?'} expansions\n` +
      `budget used since: ${counters.expansions_since_commit ?? '?'} expansions ` +
      `(${counters.budget_nodes ?? '?'} per tick)` +
      (neighbours ? `\n${neighboursText(neighbours.count, neighbours.horizon_s)}` : '');
  }
}
