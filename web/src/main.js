// The page's entry: the join form (or the room, role and name from the URL), then one room
// view wired from the modules: net -> room state -> scene/effects/overlays, input -> the role
// (roles/: shooter, pilot, spectator, chosen once) -> cameras and net, the HUD (the game's
// scoreboard, kill feed and round timer too) and the sound. One animation loop; the frame delta
// is clamped; nothing allocated per frame.

import { Connection } from './net.js';
import { RoomState } from './room.js';
import { MotionLibrary } from './motion.js';
import { AvatarView, Stage, createRenderer } from './scene.js';
import { RocketView } from './effects.js';
import { TreeOverlay } from './overlay.js';
import { NeighbourOverlay } from './neighbourOverlay.js';
import { Input } from './input.js';
import { Hud } from './hud.js';
import { GameHud } from './gameHud.js';
import { Sound } from './sound.js';
import { playRoomSounds } from './soundCues.js';
import { bindMuteButton } from './muteButton.js';
import { createShooter } from './roles/shooter.js';
import { createPilot } from './roles/pilot.js';
import { createSpectator } from './roles/spectator.js';

/** Each role a visitor may pick on the page, by name, to the factory of its part of the view. */
const ROLES = Object.freeze({ shooter: createShooter, pilot: createPilot, spectator: createSpectator });
/** Roles a visitor may pick on the page. */
export const PAGE_ROLES = Object.keys(ROLES);
const MAX_FRAME_S = 0.1;
const MAX_ERRORS = 20;

const params = new URLSearchParams(location.search);

async function showJoinForm() {
  const form = document.getElementById('join');
  form.hidden = false;
  const roomSelect = document.getElementById('join-room');
  try {
    const rooms = await (await fetch('rooms')).json();
    for (const r of rooms) {
      const option = document.createElement('option');
      option.value = r.name;
      option.textContent = `${r.name} (${r.scene}, ${r.avatars} avatars)`;
      roomSelect.appendChild(option);
    }
  } catch (e) {
    document.getElementById('join-error').textContent = `cannot list the rooms: ${e}`;
  }
  const role = params.get('role');
  if (PAGE_ROLES.includes(role)) document.getElementById('join-role').value = role;
  if (params.get('name')) document.getElementById('join-name').value = params.get('name');
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const next = new URLSearchParams(location.search);
    next.set('room', roomSelect.value);
    next.set('role', document.getElementById('join-role').value);
    next.set('name', document.getElementById('join-name').value.trim() || 'visitor');
    location.search = next.toString();  // a link that drops you straight in
  });
}

function startRoom(settings) {
  document.getElementById('join').hidden = true;
  document.getElementById('hud').hidden = false;
  const container = document.getElementById('stage');
  const { renderer, scene, camera } = createRenderer(container);
  const hud = new Hud();
  const room = new RoomState();
  const stage = new Stage(scene);
  const avatars = new AvatarView(scene);
  const rockets = new RocketView(scene, room);
  const overlay = new TreeOverlay(scene);
  const neighbours = new NeighbourOverlay(scene);
  const input = new Input(renderer.domElement);
  const wsUrl = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
  const conn = new Connection({ url: wsUrl, ...settings });
  const sound = new Sound();
  sound.unlockOnGesture(window);
  bindMuteButton(document.getElementById('mute'), sound, window);

  let library = null;
  let libraryUrl = '';
  let sceneUrl = '';
  let placed = false;
  let avatarsDirty = true;
  let me = 0;
  // The page's counters; the role adds its own.
  const stats = { frames: 0, fps: 0, pose_ms: 0, errors: [] };
  // The errors met (decoding, keyframes, continuations, the server's), the last MAX_ERRORS kept.
  const reportError = (text) => {
    stats.errors.push(text);
    if (stats.errors.length > MAX_ERRORS) stats.errors.shift();
  };
  const gameHud = new GameHud(room, {
    player: () => me,
    serverMs: () => conn.clock.serverMs(performance.now()),
  });
  playRoomSounds(room, sound, {
    player: () => me,
    listener: () => [camera.position.x, camera.position.y, camera.position.z],
    avatarPosition: (id) => {
      const p = avatars.pelvis.get(id);
      return p ? [p.x, p.y, p.z] : null;
    },
  });
  const role = ROLES[settings.role]({
    conn, room, input, hud, stats, camera, canvas: renderer.domElement, avatars, overlay, neighbours,
    get player() { return me; },
    follow: settings.follow,
  });

  async function loadAssets(welcome) {
    if (welcome.library_url !== libraryUrl) {
      const doc = await (await fetch(welcome.library_url)).json();
      library = new MotionLibrary(doc, welcome.library_url);
      libraryUrl = welcome.library_url;
      room.setLibrary(library);
    }
    if (welcome.scene_url !== sceneUrl) {
      stage.load(await (await fetch(welcome.scene_url)).json());
      sceneUrl = welcome.scene_url;
    }
    if (!placed) {
      role.place(stage.cameraSpot(0), stage.doc.bounds);
      placed = true;
    }
  }

  conn.addEventListener('state', (e) => hud.connection(e.detail.state, e.detail.detail));
  conn.addEventListener('welcome', (e) => {
    const w = e.detail;
    me = w.player;
    rockets.player = me;
    loadAssets(w).catch((err) => reportError(`assets: ${err.message}`));
    role.join(w);
  });
  conn.addEventListener('message', (e) => {
    const m = e.detail;
    switch (m.type) {
      case 'keyframe':
        try {
          room.applyKeyframe(m);
        } catch (err) {
          reportError(`keyframe: ${err.message}`);
        }
        avatarsDirty = true;
        break;
      case 'events':
        room.applyEvents(m);
        break;
      case 'error':
        reportError(`${m.code}: ${m.message}`);
        break;
      default:
        role.message(m);
        break;
    }
  });
  conn.addEventListener('continuations', (e) => room.applyContinuations(e.detail));
  conn.addEventListener('protocol_error', (e) => reportError(`decode: ${e.detail.code} ${e.detail.field}`));
  room.addEventListener('stream_lost', (e) => reportError(`continuation: ${e.detail.message}`));
  room.addEventListener('avatars', () => {
    avatarsDirty = true;
  });
  room.addEventListener('players', () => {
    avatarsDirty = true;
  });
  // A knocked-out avatar's label says so until it respawns.
  room.addEventListener('knockout', () => {
    avatarsDirty = true;
  });
  room.addEventListener('respawn', () => {
    avatarsDirty = true;
  });

  input.addEventListener('click', (e) => role.click(e.detail.x, e.detail.y));
  input.addEventListener('command', () => role.command());
  window.addEventListener('keydown', (e) => role.key(e.code));

  // HUD text a few times per second.
  let fpsFrames = 0;
  let fpsStart = performance.now();
  setInterval(() => {
    const now = performance.now();
    stats.fps = (1000 * fpsFrames) / Math.max(1, now - fpsStart);
    fpsFrames = 0;
    fpsStart = now;
    hud.figures({
      ping_ms: conn.clock.rtt_ms, tick_hz: conn.welcome?.tick_hz, avatars: room.avatars.size,
      players: room.players.size, fps: stats.fps,
    });
    hud.role(`${role.name} ${settings.name ?? ''} (player ${me || '-'})`, role.hudText());
  }, 500);

  let last = performance.now();
  renderer.setAnimationLoop(() => {
    const now = performance.now();
    const dt = Math.min(MAX_FRAME_S, Math.max(0, (now - last) / 1000));
    last = now;
    const timeS = conn.clock.serverMs(now) / 1000;
    if (avatarsDirty) {
      avatars.sync(room);
      avatarsDirty = false;
    }
    role.update(dt);
    stage.update(timeS);
    if (library) {
      const t0 = performance.now();
      avatars.update(room, library, timeS, camera);
      stats.pose_ms = 0.9 * stats.pose_ms + 0.1 * (performance.now() - t0);
      // The followed avatar's neighbours, by the pelvis positions just posed (the role shows and
      // hides them).
      if (neighbours.followed !== null) neighbours.update(room, library, avatars.pelvis, timeS);
    }
    rockets.update(timeS);
    renderer.render(scene, camera);
    ++stats.frames;
    ++fpsFrames;
  });
  conn.open();

  // For the browser tests and the figures script: read-only views of the page's state.
  window.feint = {
    conn, room, stats, avatars, overlay, role, hud, gameHud,
    /** The followed avatar's neighbours drawn: followed, count, shownIds(), boxes, visible. */
    neighbours,
    /** The page's sound: muted, state, played, counts by kind, skipped. */
    sound,
    get player() { return me; },
    get avatar() { return role.avatar; },
    get following() { return role.following; },
    get motionsLoaded() { return library !== null; },
    /** Draw calls of the last frame rendered. */
    get drawCalls() { return renderer.info.render.calls; },
    /** Avatars drawn in the last frame, and of those the ones posed in it. */
    get avatarsDrawn() { return avatars.drawn; },
    get avatarsPosed() { return avatars.posed; },
    serverTime() { return conn.clock.serverMs(performance.now()) / 1000; },
    cameraPosition() { return [camera.position.x, camera.position.y, camera.position.z]; },
    viewYaw() { return role.viewYaw(); },
    pelvis(id) {
      const p = avatars.pelvis.get(id);
      return p ? [p.x, p.y, p.z] : null;
    },
    /** The spectator's follow(id) (undefined for the other roles). */
    follow: role.follow,
    screenOf(id) {
      const p = avatars.pelvis.get(id);
      if (!p) return null;
      const v = p.clone().project(camera);
      const rect = renderer.domElement.getBoundingClientRect();
      return [rect.left + ((v.x + 1) / 2) * rect.width, rect.top + ((1 - v.y) / 2) * rect.height];
    },
  };
}

const room = params.get('room');
const role = params.get('role');
if (room && PAGE_ROLES.includes(role)) {
  const avatar = params.get('avatar');
  const follow = params.get('follow');
  startRoom({
    room,
    role,
    name: params.get('name') || role,
    token: params.get('token') || undefined,
    avatar: avatar !== null && /^\d+$/.test(avatar) ? Number(avatar) : undefined,
    // A spectator's ?follow=ID: follows that avatar, tree and all, once it is in the room.
    follow: follow !== null && /^\d+$/.test(follow) ? Number(follow) : undefined,
  });
} else {
  showJoinForm();
}
