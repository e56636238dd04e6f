// The connection to a room: WebSocket, hello/welcome, decoding with the protocol's JS codec,
// the server clock (ping/pong offset), and reconnection with backoff that restores the role.

import { decodeServerMessage, encode } from '/protocol/codec.js';
import { decodeContinuations } from '/protocol/continuationCodec.js';
import { BinaryFrameKind, binaryFrameKind } from '/protocol/frameHeader.js';
import { decodeRocketEvents } from '/protocol/rocketCodec.js';

/** Connection states shown in the HUD. */
export const ConnectionState = Object.freeze({
  CONNECTING: 'connecting',
  JOINED: 'joined',
  RECONNECTING: 'reconnecting',
  REFUSED: 'refused',
});

/** Reconnection delays (seconds): doubling from the first to the cap, with some jitter. */
export const BACKOFF = Object.freeze({ first_s: 0.5, max_s: 8, jitter: 0.2 });

/** The delay before reconnection attempt `attempt` (0-based), in seconds, jitter in [0, 1). */
export function backoffSeconds(attempt, random = 0.5, backoff = BACKOFF) {
  const base = Math.min(backoff.max_s, backoff.first_s * 2 ** attempt);
  return base * (1 - backoff.jitter + 2 * backoff.jitter * random);
}

/**
 * Estimates the room clock from ping/pong: offset = t - (sent + received) / 2, keeping the
 * sample of the shortest round trip among the recent ones (the least queued).
 */
export class ServerClock {
  constructor(window = 8) {
    this.m_window = window;
    this.m_samples = [];
    /** Milliseconds to add to the local clock to read the room clock. */
    this.offset_ms = 0;
    /** The last round trip (milliseconds). */
    this.rtt_ms = NaN;
    /** True once a pong or a welcome has set the offset. */
    this.synced = false;
  }

  /** A first guess from a message stamped `serverMs` received at local `localMs`. */
  seed(serverMs, localMs) {
    this.m_samples.length = 0;
    this.offset_ms = serverMs - localMs;
    this.synced = true;
  }

  /** Takes a pong: sent at local sentMs, received at local receivedMs, stamped serverMs. */
  pong(sentMs, receivedMs, serverMs) {
    const rtt = receivedMs - sentMs;
    this.rtt_ms = rtt;
    this.m_samples.push({ rtt, offset: serverMs - (sentMs + receivedMs) / 2 });
    if (this.m_samples.length > this.m_window) this.m_samples.shift();
    let best = this.m_samples[0];
    for (const s of this.m_samples) if (s.rtt < best.rtt) best = s;
    this.offset_ms = best.offset;
    this.synced = true;
  }

  /** The room clock (milliseconds) at local time localMs. */
  serverMs(localMs) {
    return localMs + this.offset_ms;
  }
}

const PING_INTERVAL_MS = 1000;

/** The protocol versions the page speaks (its hello offers them all; the server picks one). */
export const PAGE_VERSIONS = Object.freeze([1, 2, 3, 4, 5, 6, 7]);

/**
 * A rocket event frame's meaning (protocol 5) as the events message codec.js would decode from
 * the same records in JSON: every list present, only launched, ended and health filled, no
 * round. So whoever applies events (RoomState.applyEvents) takes the frame as one more events
 * message of its tick, in the order the server sends them (the frame comes before the events).
 */
function rocketEventsMessage(frame) {
  return {
    type: 'events',
    time_ms: frame.time_ms,
    joined: [],
    spawned: [],
    segments: [],
    launched: frame.launched,
    ended: frame.ended,
    health: frame.health,
    knockouts: [],
    scores: [],
    removed: [],
    far: [],
    left: [],
  };
}

/**
 * One client of one room. Emits (EventTarget) 'state' {state, detail}, 'welcome', 'message'
 * (every decoded server message, meaning form; a rocket event frame of protocol 5 comes as an
 * events message holding its launches, ends and health changes), 'continuations' (every
 * decoded continuation frame, meaning form), 'binary' (any other binary frame, an ArrayBuffer:
 * pose snapshots) and 'protocol_error' (a text, continuation or rocket event frame the codec
 * refused: {code, message, field}).
 */
export class Connection extends EventTarget {
  /**
   * @param {object} settings {url, room, role, name, token?, avatar?, now?: () => ms}
   */
  constructor(settings) {
    super();
    this.m_settings = { ...settings };
    this.m_now = settings.now ?? (() => performance.now());
    this.m_socket = null;
    this.m_attempt = 0;
    this.m_timer = null;
    this.m_pingTimer = null;
    this.m_pingId = 0;
    this.m_pingsSent = new Map();
    this.m_closedByUser = false;
    this.m_seq = 0;
    /** The room clock. */
    this.clock = new ServerClock();
    /** The current state (ConnectionState). */
    this.state = ConnectionState.CONNECTING;
    /** The last welcome (meaning form), or null. */
    this.welcome = null;
    /** How many times the connection was (re)established. */
    this.joins = 0;
    /** Seconds until the next attempt, while reconnecting. */
    this.retry_in_s = 0;
  }

  /** Opens the connection (and keeps it open until close()). */
  open() {
    this.m_closedByUser = false;
    this.connect();
  }

  /** Closes for good (no reconnection). */
  close() {
    this.m_closedByUser = true;
    clearTimeout(this.m_timer);
    clearInterval(this.m_pingTimer);
    if (this.m_socket) this.m_socket.close(1000, 'bye');
  }

  /** The next input sequence number (shared by cam, fire and cmd). */
  nextSeq() {
    return ++this.m_seq;
  }

  /** Sends a message given in meaning form; false when not joined. */
  send(message) {
    if (!this.m_socket || this.m_socket.readyState !== WebSocket.OPEN) return false;
    this.m_socket.send(encode(message));
    return true;
  }

  setState(state, detail = '') {
    this.state = state;
    this.dispatchEvent(new CustomEvent('state', { detail: { state, detail } }));
  }

  connect() {
    this.setState(this.joins === 0 ? ConnectionState.CONNECTING : ConnectionState.RECONNECTING,
      this.joins === 0 ? '' : `attempt ${this.m_attempt + 1}`);
    let socket;
    try {
      socket = new WebSocket(this.m_settings.url);
    } catch (e) {
      this.scheduleReconnect(String(e));
      return;
    }
    socket.binaryType = 'arraybuffer';
    this.m_socket = socket;
    socket.onopen = () => {
      const s = this.m_settings;
      const hello = { type: 'hello', versions: [...PAGE_VERSIONS], role: s.role, room: s.room };
      if (s.name) hello.name = s.name;
      if (s.token) hello.token = s.token;
      if (s.role === 'pilot' && s.avatar !== undefined && s.avatar !== null) hello.avatar = s.avatar;
      socket.send(encode(hello));
    };
    socket.onmessage = (e) => this.receive(e.data);
    socket.onclose = (e) => {
      if (this.m_socket !== socket) return;
      this.m_socket = null;
      clearInterval(this.m_pingTimer);
      if (this.m_closedByUser) return;
      this.scheduleReconnect(`closed ${e.code}${e.reason ? ` (${e.reason})` : ''}`);
    };
  }

  scheduleReconnect(why) {
    const delay = backoffSeconds(this.m_attempt, Math.random());
    ++this.m_attempt;
    this.retry_in_s = delay;
    this.setState(ConnectionState.RECONNECTING, `${why}; retrying in ${delay.toFixed(1)} s`);
    clearTimeout(this.m_timer);
    this.m_timer = setTimeout(() => this.connect(), delay * 1000);
  }

  receive(data) {
    if (typeof data !== 'string') {
      const kind = binaryFrameKind(data);
      if (kind === BinaryFrameKind.CONTINUATIONS) {
        const frame = decodeContinuations(data);
        if (frame.ok) this.dispatchEvent(new CustomEvent('continuations', { detail: frame.value }));
        else this.dispatchEvent(new CustomEvent('protocol_error', { detail: frame.error }));
      } else if (kind === BinaryFrameKind.ROCKETS) {
        const frame = decodeRocketEvents(data);
        if (frame.ok) this.dispatchEvent(new CustomEvent('message', { detail: rocketEventsMessage(frame.value) }));
        else this.dispatchEvent(new CustomEvent('protocol_error', { detail: frame.error }));
      } else {
        this.dispatchEvent(new CustomEvent('binary', { detail: data }));
      }
      return;
    }
    const result = decodeServerMessage(data);
    if (!result.ok) {
      this.dispatchEvent(new CustomEvent('protocol_error', { detail: result.error }));
      return;
    }
    const m = result.message;
    const now = this.m_now();
    if (m.type === 'welcome') {
      this.welcome = m;
      this.m_attempt = 0;
      ++this.joins;
      this.clock.seed(m.server_time_ms, now);
      // A pilot gets its avatar back after a reconnect.
      if (m.role === 'pilot' && m.avatar !== undefined) this.m_settings.avatar = m.avatar;
      this.m_seq = 0;
      this.dispatchEvent(new CustomEvent('welcome', { detail: m }));
      this.setState(ConnectionState.JOINED);
      this.ping();
      clearInterval(this.m_pingTimer);
      this.m_pingTimer = setInterval(() => this.ping(), PING_INTERVAL_MS);
    } else if (m.type === 'pong') {
      const sent = this.m_pingsSent.get(m.id);
      if (sent !== undefined) {
        this.m_pingsSent.delete(m.id);
        this.clock.pong(sent, now, m.server_time_ms);
      }
    } else if (m.type === 'error' && this.state !== ConnectionState.JOINED) {
      // Refused at the door (unknown room, pilot without an avatar...): say so, try later.
      this.setState(ConnectionState.REFUSED, `${m.code}: ${m.message}`);
    }
    this.dispatchEvent(new CustomEvent('message', { detail: m }));
  }

  ping() {
    const id = ++this.m_pingId >>> 0;
    const ct = Math.round(this.m_now());
    this.m_pingsSent.set(id, ct);
    if (this.m_pingsSent.size > 16) this.m_pingsSent.delete(this.m_pingsSent.keys().next().value);
    this.send({ type: 'ping', id, client_time_ms: ct });
  }
}
