// The page's sounds, synthesized with Web Audio (oscillators and a noise buffer; no audio files):
// launch, flight (a whoosh as a rocket sets off), explosion, hit, knockout. The AudioContext is
// made on the first user gesture, as browsers require; muting is remembered in localStorage.
// Counters (played, by kind, skipped) let the tests see what was played under headless Chromium,
// where nothing is heard.

/** The kinds of sound, each a recipe below. */
export const SOUND_KINDS = Object.freeze(['launch', 'flight', 'explosion', 'hit', 'knockout']);
/** The localStorage key of the mute state ('1' muted, '0' not). */
export const MUTE_KEY = 'feint.muted';
/** Sounds playing at once, at most (more are dropped). */
export const MAX_VOICES = 24;
const NOISE_S = 1;
const MASTER_GAIN = 0.6;

// Each recipe plays one sound at `at` (context seconds) into `out` at peak `gain`; returns the
// source that ends last (the voice is over when it ends).
const RECIPES = {
  launch(ctx, out, noise, gain, at) {
    const osc = ctx.createOscillator();
    osc.type = 'sawtooth';
    osc.frequency.setValueAtTime(320, at);
    osc.frequency.exponentialRampToValueAtTime(70, at + 0.25);
    const env = envelope(ctx, out, 0.35 * gain, at, 0.005, 0.28);
    osc.connect(env);
    osc.start(at);
    osc.stop(at + 0.3);
    return osc;
  },
  flight(ctx, out, noise, gain, at) {
    const src = noiseSource(ctx, noise);
    const band = ctx.createBiquadFilter();
    band.type = 'bandpass';
    band.Q.value = 1.5;
    band.frequency.setValueAtTime(2400, at);
    band.frequency.exponentialRampToValueAtTime(350, at + 0.7);
    src.connect(band).connect(envelope(ctx, out, 0.25 * gain, at, 0.08, 0.7));
    src.start(at);
    src.stop(at + 0.8);
    return src;
  },
  explosion(ctx, out, noise, gain, at) {
    const src = noiseSource(ctx, noise);
    const low = ctx.createBiquadFilter();
    low.type = 'lowpass';
    low.frequency.setValueAtTime(1800, at);
    low.frequency.exponentialRampToValueAtTime(90, at + 0.8);
    src.connect(low).connect(envelope(ctx, out, 0.9 * gain, at, 0.004, 0.9));
    const thump = ctx.createOscillator();
    thump.frequency.setValueAtTime(90, at);
    thump.frequency.exponentialRampToValueAtTime(35, at + 0.4);
    thump.connect(envelope(ctx, out, 0.7 * gain, at, 0.004, 0.45));
    src.start(at);
    src.stop(at + 1);
    thump.start(at);
    thump.stop(at + 0.5);
    return src;
  },
  hit(ctx, out, noise, gain, at) {
    const osc = ctx.createOscillator();
    osc.type = 'triangle';
    osc.frequency.setValueAtTime(1320, at);
    osc.frequency.setValueAtTime(990, at + 0.05);
    osc.connect(envelope(ctx, out, 0.5 * gain, at, 0.002, 0.12));
    osc.start(at);
    osc.stop(at + 0.15);
    return osc;
  },
  knockout(ctx, out, noise, gain, at) {
    const osc = ctx.createOscillator();
    osc.type = 'square';
    osc.frequency.setValueAtTime(330, at);
    osc.frequency.exponentialRampToValueAtTime(55, at + 0.6);
    osc.connect(envelope(ctx, out, 0.25 * gain, at, 0.01, 0.65));
    osc.start(at);
    osc.stop(at + 0.7);
    return osc;
  },
};

// A gain node rising to `peak` in attackS, then decaying to silence by attackS + decayS.
function envelope(ctx, out, peak, at, attackS, decayS) {
  const g = ctx.createGain();
  g.gain.setValueAtTime(0.0001, at);
  g.gain.exponentialRampToValueAtTime(Math.max(0.0002, peak), at + attackS);
  g.gain.exponentialRampToValueAtTime(0.0001, at + attackS + decayS);
  g.connect(out);
  return g;
}

function noiseSource(ctx, noise) {
  const src = ctx.createBufferSource();
  src.buffer = noise;
  return src;
}

function defaultContext() {
  const Context = globalThis.AudioContext ?? globalThis.webkitAudioContext;
  return Context ? new Context() : null;
}

/**
 * The page's sound. `muted` is read from (and written to) storage; `unlock()` (on a user
 * gesture) makes the AudioContext; `play(kind, gain)` plays a sound when unmuted and running.
 * Counters: played (sounds started), counts (by kind), skipped (not played: muted, no context
 * yet, or too many playing).
 */
export class Sound {
  /**
   * @param {{storage?: Storage|null, createContext?: () => AudioContext|null}} options the
   *   mute state's storage (default localStorage) and the context's maker (tests give fakes)
   */
  constructor({ storage = globalThis.localStorage ?? null, createContext = defaultContext } = {}) {
    this.m_storage = storage;
    this.m_createContext = createContext;
    this.m_context = null;
    this.m_master = null;
    this.m_noise = null;
    this.m_voices = 0;
    this.m_listeners = [];
    this.m_muted = storage?.getItem(MUTE_KEY) === '1';
    /** Sounds started. */
    this.played = 0;
    /** Sounds started, by kind. */
    this.counts = Object.fromEntries(SOUND_KINDS.map((k) => [k, 0]));
    /** Sounds not played, by why: muted, locked (no running context yet), busy (MAX_VOICES). */
    this.skipped = { muted: 0, locked: 0, busy: 0 };
  }

  /** Whether the page is muted. */
  get muted() {
    return this.m_muted;
  }

  /** The AudioContext's state ('running', 'suspended', ...) or 'locked' before a gesture. */
  get state() {
    return this.m_context ? this.m_context.state : 'locked';
  }

  /** Mutes or unmutes (remembered); 'change' listeners are told. */
  setMuted(muted) {
    this.m_muted = Boolean(muted);
    try {
      this.m_storage?.setItem(MUTE_KEY, this.m_muted ? '1' : '0');
    } catch (e) {
      // Storage refused (private mode, quota): the state holds for this page only.
    }
    if (this.m_master) this.m_master.gain.value = this.m_muted ? 0 : MASTER_GAIN;
    for (const listener of this.m_listeners) listener(this.m_muted);
  }

  /** Toggles the mute state; returns the new one. */
  toggleMute() {
    this.setMuted(!this.m_muted);
    return this.m_muted;
  }

  /** Calls listener(muted) on every change of the mute state. */
  onChange(listener) {
    this.m_listeners.push(listener);
  }

  /** Makes (or resumes) the AudioContext: call it from a user gesture. */
  unlock() {
    if (!this.m_context) {
      let ctx = null;
      try {
        ctx = this.m_createContext();
      } catch (e) {
        ctx = null;  // no Web Audio here: the page stays silent
      }
      if (!ctx) return;
      this.m_context = ctx;
      const master = ctx.createGain();
      master.gain.value = this.m_muted ? 0 : MASTER_GAIN;
      const compressor = ctx.createDynamicsCompressor();
      master.connect(compressor).connect(ctx.destination);
      this.m_master = master;
      const noise = ctx.createBuffer(1, Math.round(ctx.sampleRate * NOISE_S), ctx.sampleRate);
      const data = noise.getChannelData(0);
      for (let i = 0; i < data.length; ++i) data[i] = 2 * Math.random() - 1;
      this.m_noise = noise;
    }
    if (this.m_context.state === 'suspended') this.m_context.resume().catch(() => {});
  }

  /** Unlocks on the first pointer or key gesture on `target` (the window). */
  unlockOnGesture(target) {
    const unlock = () => this.unlock();
    target.addEventListener('pointerdown', unlock, { capture: true });
    target.addEventListener('keydown', unlock, { capture: true });
  }

  /** Plays a sound of `kind` at `gain` (0..1); returns whether it was started. */
  play(kind, gain = 1) {
    const recipe = RECIPES[kind];
    if (!recipe || !(gain > 0)) return false;
    if (this.m_muted) {
      ++this.skipped.muted;
      return false;
    }
    if (!this.m_context || this.m_context.state !== 'running') {
      ++this.skipped.locked;
      return false;
    }
    if (this.m_voices >= MAX_VOICES) {
      ++this.skipped.busy;
      return false;
    }
    const ctx = this.m_context;
    const last = recipe(ctx, this.m_master, this.m_noise, Math.min(1, gain), ctx.currentTime + 0.01);
    ++this.m_voices;
    last.onended = () => --this.m_voices;
    ++this.played;
    ++this.counts[kind];
    return true;
  }
}
