// The shooter: first person, WASD walks, the mouse looks (pointer lock after the first click),
// a click fires. It keeps the server's idea of its camera current (`cam`, rate-limited while
// it moves), asks to fire, and counts its shots, the server's answers and its rockets' outcomes
// (a hit that scores flashes the marker, a knockout by it the larger one).

import { FirstPersonCamera } from '../cameras.js';
import { hitRateText } from '../hud.js';
import { defineRole } from './role.js';

const CAM_INTERVAL_MS = 100;  // camera updates (<= 20 Hz allowed)
const FIRE_INTERVAL_MS = 100; // the server's minimum fire interval
const CAM_MATCH_M = 0.05;     // a fire origin this near the last camera sent needs no new one

/** The shooter of one room view (see role.js). */
export function createShooter(view) {
  const { conn, input, hud, room, stats } = view;
  const eye = new FirstPersonCamera(view.camera);
  input.wantLock = true;
  hud.crosshair(true);
  Object.assign(stats, { shots: 0, accepted: 0, refused: 0, hits: 0, knockouts: 0, ended: 0, last_refusal: '' });

  let lastCam = -Infinity;
  let lastFire = -Infinity;
  const camSent = [NaN, NaN, NaN];
  function sendCam(force) {
    const now = performance.now();
    if (!force && now - lastCam < CAM_INTERVAL_MS) return;
    const p = eye.position;
    if (conn.send({ type: 'cam', seq: conn.nextSeq(), position_m: [p.x, p.y, p.z], yaw_rad: eye.yaw, pitch_rad: eye.pitch })) {
      lastCam = now;
      camSent[0] = p.x;
      camSent[1] = p.y;
      camSent[2] = p.z;
    }
  }
  function fire() {
    const now = performance.now();
    if (now - lastFire < FIRE_INTERVAL_MS) return;
    lastFire = now;
    const p = eye.position;
    // The server checks the origin against the camera it knows: tell it where we are first.
    if (!(Math.hypot(p.x - camSent[0], p.y - camSent[1], p.z - camSent[2]) < CAM_MATCH_M)) sendCam(true);
    if (conn.send({ type: 'fire', seq: conn.nextSeq(), origin_m: [p.x, p.y, p.z], yaw_rad: eye.yaw, pitch_rad: eye.pitch })) {
      ++stats.shots;
    }
  }

  room.addEventListener('end', (e) => {
    const { end, rocket } = e.detail;
    const me = view.player;
    if (!rocket || rocket.shooter !== me || me === 0) return;
    ++stats.ended;
    // A rocket that hits an avatar lying knocked out scores nothing: neither a hit, as the
    // server's scoreboard counts them, nor a marker (the end comes before the tick's knockouts,
    // so an avatar this rocket knocks out is not down yet).
    if (end.outcome === 'hit' && !room.avatars.get(end.avatar)?.knocked_out) {
      ++stats.hits;
      hud.hitMarker('hit');
    }
  });
  // A knockout by one of our rockets (protocol 4, after the hit's end in the same message).
  room.addEventListener('knockout', (e) => {
    const me = view.player;
    if (me === 0 || e.detail.by !== me) return;
    ++stats.knockouts;
    hud.hitMarker('ko');
  });

  return defineRole({
    name: 'shooter',
    join() {
      sendCam(true);
    },
    place(spot, bounds) {
      eye.bounds = bounds;
      eye.place(spot);
      sendCam(true);
    },
    message(m) {
      if (m.type !== 'fire_ack') return;
      if (m.accepted) ++stats.accepted;
      else {
        ++stats.refused;
        stats.last_refusal = m.reason ?? '';
      }
    },
    click() {
      fire();
    },
    update(dtS) {
      if (eye.update(dtS, input) && conn.state === 'joined') sendCam(false);
    },
    hudText() {
      return `shots ${stats.shots}, hits ${stats.hits}, hit rate ${hitRateText(stats.hits, stats.ended)}`;
    },
    viewYaw() {
      return eye.yaw;
    },
  });
}
