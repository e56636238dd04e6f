// What the client knows of its room: avatars and their segment tracks, rockets in flight,
// players. Fed with decoded keyframes, events and continuation frames (meaning form); announces
// what happened to whoever listens (effects, HUD) through EventTarget events.

import { SegmentTrack } from './motion.js';

/**
 * The room state. Events: 'launch' {rocket}, 'end' {end, rocket}, 'health' {avatar, health},
 * 'avatars' (the set of avatars changed), 'players', 'stream_lost' {avatar, time_s, message} (a
 * continuation the held segments cannot follow: the page lost the stream).
 */
export class RoomState extends EventTarget {
  constructor() {
    super();
    /** Avatars by id: {id, track: SegmentTrack, health, pilot, index}. */
    this.avatars = new Map();
    /** Rockets in flight by id: {id, shooter, position_m, velocity_mps, time_s, life_s}. */
    this.rockets = new Map();
    /** Players by id: {id, role, name}. */
    this.players = new Map();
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
    const waiting = this.m_waiting;
    this.m_waiting = [];
    for (const apply of waiting) apply();
  }

  /** Forgets everything (before a keyframe). */
  clear() {
    this.avatars.clear();
    this.rockets.clear();
    this.players.clear();
    this.dispatchEvent(new Event('avatars'));
    this.dispatchEvent(new Event('players'));
  }

  avatar(id) {
    let a = this.avatars.get(id);
    if (!a) {
      a = { id, track: new SegmentTrack(), health: 0, max_health: 100, pilot: undefined };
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

  launch(timeMs, r) {
    const rocket = {
      id: r.rocket,
      shooter: r.shooter,
      position_m: r.position_m,
      velocity_mps: r.velocity_mps,
      time_s: timeMs / 1000,
      life_s: r.life_ms / 1000,
    };
    this.rockets.set(rocket.id, rocket);
    this.dispatchEvent(new CustomEvent('launch', { detail: { rocket } }));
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
    }
    this.time_s = k.time_ms / 1000;
    for (const p of k.players) this.players.set(p.player, { id: p.player, role: p.role, name: p.name });
    for (const s of k.avatars) {
      const a = this.avatar(s.avatar);
      a.health = s.health;
      a.max_health = Math.max(a.max_health, s.health);
      a.pilot = s.pilot;
    }
    this.addSegments(k.time_ms, k.segments);
    for (const r of k.rockets) this.launch(k.time_ms, r);
    ++this.updates;
    this.dispatchEvent(new Event('avatars'));
    this.dispatchEvent(new Event('players'));
  }

  /**
   * Applies an events message, in the protocol's order (after a continuation frame waiting for
   * the library, it waits too).
   */
  applyEvents(e) {
    if (this.m_waiting.length > 0) {
      this.m_waiting.push(() => this.applyEvents(e));
      return;
    }
    this.time_s = e.time_ms / 1000;
    for (const p of e.joined) this.players.set(p.player, { id: p.player, role: p.role, name: p.name });
    for (const s of e.spawned) {
      const a = this.avatar(s.avatar);
      a.health = s.health;
      a.max_health = Math.max(a.max_health, s.health);
      a.pilot = s.pilot;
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
    for (const id of e.removed) this.avatars.delete(id);
    for (const id of e.left) {
      this.players.delete(id);
      for (const a of this.avatars.values()) if (a.pilot === id) a.pilot = undefined;
    }
    ++this.updates;
    if (added || e.spawned.length || e.removed.length || e.joined.length || e.left.length) {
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
