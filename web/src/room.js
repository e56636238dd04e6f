// What the client knows of its room: avatars and their segment tracks, rockets in flight,
// players, and the game (protocol 4: knockouts, scores, the round). Fed with decoded keyframes,
// events and continuation frames (meaning form); announces what happened to whoever listens
// (effects, HUD, sound) through EventTarget events.

import { SegmentTrack } from './motion.js';

/**
 * The room state. Events: 'launch' {rocket, keyframe} (keyframe: a rocket in flight that a
 * keyframe names, not a launch), 'end' {end, rocket}, 'health' {avatar, health},
 * 'knockout' {avatar, by, time_s} (avatar knocked out by a rocket of player `by`, 0 = the
 * room's launcher), 'respawn' {avatar, time_s} (a held avatar spawned again: it starts over),
 * 'scores' (the scores or the round changed), 'round' {round, end_ms, start_ms} (a round began),
 * 'avatars' (the set of avatars changed), 'players', 'stream_lost' {avatar, time_s, message} (a
 * continuation the held segments cannot follow: the page lost the stream).
 */
export class RoomState extends EventTarget {
  constructor() {
    super();
    /**
     * Avatars by id: {id, track: SegmentTrack, health, max_health, pilot, knocked_out}; an
     * avatar knocked out (protocol 4) stays so until it spawns again.
     */
    this.avatars = new Map();
    /** Rockets in flight by id: {id, shooter, position_m, velocity_mps, time_s, life_s}. */
    this.rockets = new Map();
    /** Players by id: {id, role, name}. */
    this.players = new Map();
    /**
     * The scores of the round by player id: {player, shots, hits, knockouts} (protocol 4; every
     * player who fired has one, a player who leaves loses it).
     */
    this.scores = new Map();
    /**
     * The round playing, {round, end_ms, start_ms?} (room clock; start_ms when an events message
     * began it, a keyframe does not say), or null when the room has no rounds.
     */
    this.round = null;
    /** Room time (seconds) of the last keyframe or events message. */
    this.time_s = 0;
    /** Messages applied (keyframes + events). */
    this.updates = 0;
    /** Continuations applied (records of continuation frames, protocol 3). */
    this.continued = 0;
    /** Whether the last keyframe is whole (every part of a split one has come). */
    this.keyframeComplete = false;
    /** The motion library (setLibrary), which places continuations; null until it has loaded. */
    this.motionLibrary = null;
    this.m_nextPart = 0;
    // A continuation frame that came before the library, and the messages after it, in order.
    this.m_waiting = [];
  }

  /**
   * Takes the motion library, once loaded, and applies the continuation frame that waited for
   * it and the messages that came after that one.
   */
  setLibrary(library) {
    this.motionLibrary = library;
    for (const a of this.avatars.values()) this.checkKnockedOut(a);
    const waiting = this.m_waiting;
    this.m_waiting = [];
    for (const apply of waiting) apply();
  }

  /** Forgets everything (before a keyframe). */
  clear() {
    this.avatars.clear();
    this.rockets.clear();
    this.players.clear();
    this.scores.clear();
    this.round = null;
    this.dispatchEvent(new Event('avatars'));
    this.dispatchEvent(new Event('players'));
  }

  avatar(id) {
    let a = this.avatars.get(id);
    if (!a) {
      a = { id, track: new SegmentTrack(), health: 0, max_health: 100, pilot: undefined, knocked_out: false, spawns: 0 };
      this.avatars.set(id, a);
    }
    return a;
  }

  // Segments of an avatar not known yet (its spawn was in a message the page could not
  // decode) add it; returns whether they did, so that the set's change is announced.
  addSegments(timeMs, segments) {
    const known = this.avatars.size;
    for (const s of segments) {
      const a = this.avatar(s.avatar);
      a.track.add(s.clip, (timeMs + s.start_offset_ms) / 1000, s.x_m, s.z_m, s.yaw_rad, s.blend_frames);
      a.track.prune(timeMs / 1000);
    }
    return this.avatars.size !== known;
  }

  /**
   * A keyframe says no more than an avatar's health: one at 0 health is knocked out if it plays
   * a knockout clip (a room without knockouts lets avatars go on at 0). Until the library has
   * loaded, 0 health is taken for a knockout; setLibrary checks again.
   */
  checkKnockedOut(a) {
    if (!a.knocked_out || !this.motionLibrary) return;
    const playing = a.track.current(this.time_s);
    a.knocked_out = playing !== null && this.motionLibrary.clips.get(playing.clip)?.knockout === true;
  }

  // A player's score of the round (totals), as the server sends it.
  setScore(s) {
    this.scores.set(s.player, { player: s.player, shots: s.shots, hits: s.hits, knockouts: s.knockouts });
  }

  // A round begins at startMs if known (its scores start from zero), or the room has none.
  setRound(round, endMs, startMs) {
    this.scores.clear();
    this.round = round === undefined ? null : { round, end_ms: endMs };
    if (this.round && startMs !== undefined) this.round.start_ms = startMs;
  }

  launch(timeMs, r, keyframe = false) {
    const rocket = {
      id: r.rocket,
      shooter: r.shooter,
      position_m: r.position_m,
      velocity_mps: r.velocity_mps,
      time_s: timeMs / 1000,
      life_s: r.life_ms / 1000,
    };
    this.rockets.set(rocket.id, rocket);
    this.dispatchEvent(new CustomEvent('launch', { detail: { rocket, keyframe } }));
  }

  /**
   * Applies a keyframe: the whole state as of its time. A split keyframe comes in parts 0 ..
   * parts-1, in order: part 0 replaces the state, the others add to it; `keyframeComplete`
   * tells whether the last part has come. A part out of order throws (the caller reports it).
   */
  applyKeyframe(k) {
    const part = k.part ?? 0;
    if (part !== 0 && part !== this.m_nextPart) {
      throw new Error(`keyframe part ${part} where part ${this.m_nextPart} was due`);
    }
    this.m_nextPart = k.parts !== undefined && part + 1 < k.parts ? part + 1 : 0;
    this.keyframeComplete = this.m_nextPart === 0;
    if (part === 0) {
      this.m_waiting.length = 0;  // what waited for the library is of a state this one replaces
      this.clear();
      this.setRound(k.round, k.round_end_ms);
    }
    this.time_s = k.time_ms / 1000;
    for (const p of k.players) this.players.set(p.player, { id: p.player, role: p.role, name: p.name });
    for (const s of k.avatars) {
      const a = this.avatar(s.avatar);
      a.health = s.health;
      a.max_health = Math.max(a.max_health, s.health);
      a.pilot = s.pilot;
      a.knocked_out = s.health <= 0;
    }
    this.addSegments(k.time_ms, k.segments);
    for (const s of k.avatars) this.checkKnockedOut(this.avatars.get(s.avatar));
    for (const r of k.rockets) this.launch(k.time_ms, r, true);
    for (const s of k.scores ?? []) this.setScore(s);
    ++this.updates;
    this.dispatchEvent(new Event('avatars'));
    this.dispatchEvent(new Event('players'));
    this.dispatchEvent(new Event('scores'));
  }

  /**
   * Applies an events message, in the protocol's order (after a continuation frame waiting for
   * the library, it waits too). `far` (protocol 6) drops avatars as `removed` does.
   */
  applyEvents(e) {
    if (this.m_waiting.length > 0) {
      this.m_waiting.push(() => this.applyEvents(e));
      return;
    }
    this.time_s = e.time_ms / 1000;
    for (const p of e.joined) this.players.set(p.player, { id: p.player, role: p.role, name: p.name });
    const respawned = [];
    for (const s of e.spawned) {
      // A spawn of an avatar held already starts it over (protocol 4, a respawn): its segments
      // are dropped, so nothing blends from where it lay.
      const held = this.avatars.get(s.avatar);
      if (held) {
        held.track.clear();
        respawned.push(s.avatar);
      }
      const a = this.avatar(s.avatar);
      a.health = s.health;
      a.max_health = Math.max(a.max_health, s.health);
      a.pilot = s.pilot;
      a.knocked_out = false;
      ++a.spawns;  // the view poses it anew, not where it was
    }
    const added = this.addSegments(e.time_ms, e.segments);
    for (const r of e.launched) this.launch(e.time_ms, r);
    for (const end of e.ended) {
      const rocket = this.rockets.get(end.rocket) ?? null;
      this.rockets.delete(end.rocket);
      this.dispatchEvent(new CustomEvent('end', { detail: { end, rocket, time_s: this.time_s } }));
    }
    for (const h of e.health) {
      const a = this.avatars.get(h.avatar);
      if (a) a.health = h.health;
      this.dispatchEvent(new CustomEvent('health', { detail: h }));
    }
    for (const id of respawned) {
      this.dispatchEvent(new CustomEvent('respawn', { detail: { avatar: id, time_s: this.time_s } }));
    }
    for (const k of e.knockouts ?? []) {
      const a = this.avatars.get(k.avatar);
      if (a) a.knocked_out = true;
      this.dispatchEvent(new CustomEvent('knockout', { detail: { avatar: k.avatar, by: k.by, time_s: this.time_s } }));
    }
    // A new round resets every score before the message's scores apply.
    let scored = e.round !== undefined || (e.scores ?? []).length > 0;
    if (e.round !== undefined) this.setRound(e.round, e.round_end_ms, e.time_ms);
    for (const s of e.scores ?? []) this.setScore(s);
    for (const id of e.removed) this.avatars.delete(id);
    // Protocol 6: an avatar gone beyond the page's interest is dropped as if removed (nothing
    // more of it comes), so a later spawn of its id starts a new avatar with a new track. One
    // the page does not hold changes nothing.
    let dropped = 0;
    for (const id of e.far ?? []) if (this.avatars.delete(id)) ++dropped;
    for (const id of e.left) {
      this.players.delete(id);
      if (this.scores.delete(id)) scored = true;
      for (const a of this.avatars.values()) if (a.pilot === id) a.pilot = undefined;
    }
    if (e.round !== undefined) {
      this.dispatchEvent(new CustomEvent('round', { detail: { ...this.round } }));
    }
    if (scored) this.dispatchEvent(new Event('scores'));
    ++this.updates;
    if (added || e.spawned.length || e.removed.length || dropped > 0 || e.joined.length || e.left.length) {
      this.dispatchEvent(new Event('avatars'));
      this.dispatchEvent(new Event('players'));
    }
  }

  /**
   * Applies a decoded continuation frame (protocol 3, before the tick's events): each record's
   * avatar goes on with its clip from where its segments end at the record's start
   * (SegmentTrack.applyContinuation). That takes the library: a frame that comes before it
   * waits, with the messages after it, until setLibrary. A record of an avatar not held, or of
   * an end no held segment has, is announced as 'stream_lost'; the other records are applied.
   */
  applyContinuations(frame) {
    if (!this.motionLibrary || this.m_waiting.length > 0) {
      this.m_waiting.push(() => this.applyContinuations(frame));
      return;
    }
    for (const c of frame.continuations) {
      const timeS = (frame.time_ms + c.start_offset_ms) / 1000;
      const a = this.avatars.get(c.avatar);
      if (a && a.track.applyContinuation(this.motionLibrary, c.clip, timeS)) {
        a.track.prune(frame.time_ms / 1000);
        ++this.continued;
        continue;
      }
      const message = a ? `avatar ${c.avatar}: no held segment ends at ${timeS} s`
        : `avatar ${c.avatar} is not in the room`;
      this.dispatchEvent(new CustomEvent('stream_lost', { detail: { avatar: c.avatar, time_s: timeS, message } }));
    }
  }

  /** A rocket's position at room time timeS (seconds) into out [x, y, z]. */
  static rocketPosition(rocket, timeS, out) {
    const dt = Math.max(0, timeS - rocket.time_s);
    out[0] = rocket.position_m[0] + rocket.velocity_mps[0] * dt;
    out[1] = rocket.position_m[1] + rocket.velocity_mps[1] * dt;
    out[2] = rocket.position_m[2] + rocket.velocity_mps[2] * dt;
    return out;
  }
}
