// The page's entry: the join form (or the room, role and name from the URL), then one room
// view wired from the modules: net -> room state -> scene/effects/overlay, input -> cameras ->
// net, and the HUD. One animation loop; the frame delta is clamped; nothing allocated per frame.

import { Connection } from './net.js';
import { RoomState } from './room.js';
import { MotionLibrary } from './motion.js';
import { AvatarView, Stage, createRenderer } from './scene.js';
import { RocketView } from './effects.js';
import { TreeOverlay, TREE_HZ, MAX_TREE_NODES } from './overlay.js';
import { Input } from './input.js';
import { FirstPersonCamera, OrbitCamera, ThirdPersonCamera } from './cameras.js';
import { Hud, hitRateText } from './hud.js';

/** Roles a visitor may pick on the page. */
export const PAGE_ROLES = ['shooter', 'pilot', 'spectator'];
const CAM_INTERVAL_MS = 100;      // shooter's camera updates (<= 20 Hz allowed)
const FIRE_INTERVAL_MS = 100;     // the server's minimum fire interval
const CMD_VIEW_INTERVAL_MS = 250; // pilot: view-yaw refresh while a command is held
const MAX_FRAME_S = 0.1;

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
  const input = new Input(renderer.domElement);
  const wsUrl = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`;
  const conn = new Connection({ url: wsUrl, ...settings });
  const role = settings.role;
  const firstPerson = role === 'shooter' ? new FirstPersonCamera(camera) : null;
  const thirdPerson = role === 'pilot' ? new ThirdPersonCamera(camera) : null;
  const orbit = role === 'spectator' ? new OrbitCamera(camera, renderer.domElement) : null;
  input.wantLock = role === 'shooter';
  hud.crosshair(role === 'shooter');

  let library = null;
  let libraryUrl = '';
  let sceneUrl = '';
  let placed = false;
  let avatarsDirty = true;
  let me = 0;
  let myAvatar = null;
  let following = null;
  const stats = {
    frames: 0, fps: 0, pose_ms: 0, shots: 0, accepted: 0, refused: 0, hits: 0, ended: 0,
    last_refusal: '', trees: 0, errors: [], commands_sent: 0, last_command: 'none',
  };

  async function loadAssets(welcome) {
    if (welcome.library_url !== libraryUrl) {
      const doc = await (await fetch(welcome.library_url)).json();
      library = new MotionLibrary(doc, welcome.library_url);
      libraryUrl = welcome.library_url;
    }
    if (welcome.scene_url !== sceneUrl) {
      stage.load(await (await fetch(welcome.scene_url)).json());
      sceneUrl = welcome.scene_url;
    }
    if (!placed) {
      const spot = stage.cameraSpot(0);
      if (firstPerson) {
        firstPerson.bounds = stage.doc.bounds;
        firstPerson.place(spot);
      }
      if (orbit) orbit.place(spot);
      placed = true;
      if (firstPerson) sendCam(true);
    }
  }

  conn.addEventListener('state', (e) => hud.connection(e.detail.state, e.detail.detail));
  conn.addEventListener('welcome', (e) => {
    const w = e.detail;
    me = w.player;
    rockets.player = me;
    myAvatar = w.avatar ?? null;
    loadAssets(w).catch((err) => stats.errors.push(`assets: ${err.message}`));
    if (role === 'shooter') sendCam(true);
    if (role === 'pilot') sendCommand(true);
    if (role === 'spectator' && following !== null) subscribeTree(following);
  });
  conn.addEventListener('message', (e) => {
    const m = e.detail;
    switch (m.type) {
      case 'keyframe':
        room.applyKeyframe(m);
        avatarsDirty = true;
        break;
      case 'events':
        room.applyEvents(m);
        break;
      case 'tree':
        if (m.avatar === following) {
          ++stats.trees;
          hud.tree(m.avatar, overlay.show(m));
        }
        break;
      case 'fire_ack':
        if (m.accepted) ++stats.accepted;
        else {
          ++stats.refused;
          stats.last_refusal = m.reason ?? '';
        }
        break;
      case 'error':
        stats.errors.push(`${m.code}: ${m.message}`);
        if (stats.errors.length > 20) stats.errors.shift();
        break;
      default:
        break;
    }
  });
  conn.addEventListener('protocol_error', (e) => stats.errors.push(`decode: ${e.detail.code} ${e.detail.field}`));
  room.addEventListener('avatars', () => {
    avatarsDirty = true;
  });
  room.addEventListener('players', () => {
    avatarsDirty = true;
  });
  room.addEventListener('end', (e) => {
    const { end, rocket } = e.detail;
    if (!rocket || rocket.shooter !== me || me === 0) return;
    ++stats.ended;
    if (end.outcome === 'hit') {
      ++stats.hits;
      hud.hitMarker();
    }
  });

  // Shooter: camera updates and fire requests.
  let lastCam = -Infinity;
  let lastFire = -Infinity;
  const camSent = [NaN, NaN, NaN];
  function sendCam(force) {
    const now = performance.now();
    if (!force && now - lastCam < CAM_INTERVAL_MS) return;
    const p = firstPerson.position;
    if (conn.send({ type: 'cam', seq: conn.nextSeq(), position_m: [p.x, p.y, p.z], yaw_rad: firstPerson.yaw, pitch_rad: firstPerson.pitch })) {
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
    const p = firstPerson.position;
    // The server checks the origin against the camera it knows: tell it where we are first.
    if (!(Math.hypot(p.x - camSent[0], p.y - camSent[1], p.z - camSent[2]) < 0.05)) sendCam(true);
    if (conn.send({ type: 'fire', seq: conn.nextSeq(), origin_m: [p.x, p.y, p.z], yaw_rad: firstPerson.yaw, pitch_rad: firstPerson.pitch })) {
      ++stats.shots;
    }
  }

  // Pilot: the held command, relative to the view.
  let lastCmd = -Infinity;
  function sendCommand(force) {
    const now = performance.now();
    const command = input.command;
    if (!force && command === stats.last_command && (command === 'none' || now - lastCmd < CMD_VIEW_INTERVAL_MS)) return;
    if (conn.send({ type: 'cmd', seq: conn.nextSeq(), command, view_yaw_rad: thirdPerson.yaw })) {
      lastCmd = now;
      stats.last_command = command;
      ++stats.commands_sent;
    }
  }

  // Spectator: follow an avatar and watch its tree.
  function subscribeTree(id) {
    conn.send({ type: 'sub_tree', avatar: id, rate_hz: id === null ? 0 : TREE_HZ, max_nodes: MAX_TREE_NODES });
  }
  function follow(id) {
    if (following !== null && following !== id) {
      conn.send({ type: 'sub_tree', avatar: following, rate_hz: 0, max_nodes: 1 });
    }
    following = id;
    avatars.selected = id;
    overlay.hide();
    hud.tree(null, null);
    if (id !== null) subscribeTree(id);
  }

  input.addEventListener('click', (e) => {
    if (role === 'shooter') fire();
    if (role === 'spectator') {
      const rect = renderer.domElement.getBoundingClientRect();
      const x = ((e.detail.x - rect.left) / rect.width) * 2 - 1;
      const y = -((e.detail.y - rect.top) / rect.height) * 2 + 1;
      const id = avatars.pick(camera, x, y);
      if (id !== null) follow(id);
    }
  });
  input.addEventListener('command', () => {
    if (role === 'pilot') sendCommand(false);
  });
  window.addEventListener('keydown', (e) => {
    if (e.code === 'Escape' && role === 'spectator') follow(null);
  });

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
    const who = `${role} ${settings.name ?? ''} (player ${me || '-'})`;
    if (role === 'shooter') hud.role(who, `shots ${stats.shots}, hits ${stats.hits}, hit rate ${hitRateText(stats.hits, stats.ended)}`);
    if (role === 'pilot') hud.role(who, `avatar #${myAvatar ?? '-'}, command ${stats.last_command}`);
    if (role === 'spectator') hud.role(who, following === null ? 'click an avatar to follow it' : `following #${following} (Esc: stop)`);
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
    if (firstPerson && firstPerson.update(dt, input) && conn.state === 'joined') sendCam(false);
    if (thirdPerson) {
      const target = myAvatar !== null ? avatars.pelvis.get(myAvatar) : null;
      if (thirdPerson.update(dt, input, target) && input.command !== 'none') sendCommand(false);
      else if (input.command !== 'none') sendCommand(false);
    }
    if (orbit) {
      if (following !== null && !room.avatars.has(following)) follow(null);
      orbit.update(following !== null ? avatars.pelvis.get(following) : null);
    }
    stage.update(timeS);
    if (library) {
      const t0 = performance.now();
      avatars.update(room, library, timeS, camera);
      stats.pose_ms = 0.9 * stats.pose_ms + 0.1 * (performance.now() - t0);
    }
    rockets.update(timeS);
    renderer.render(scene, camera);
    ++stats.frames;
    ++fpsFrames;
  });
  conn.open();

  // For the browser tests and the figures script: read-only views of the page's state.
  window.feint = {
    conn, room, stats, avatars, overlay,
    get player() { return me; },
    get avatar() { return myAvatar; },
    get following() { return following; },
    get libraryLoaded() { return library !== null; },
    serverTime() { return conn.clock.serverMs(performance.now()) / 1000; },
    cameraPosition() { return [camera.position.x, camera.position.y, camera.position.z]; },
    viewYaw() { return thirdPerson ? thirdPerson.yaw : firstPerson ? firstPerson.yaw : 0; },
    pelvis(id) {
      const p = avatars.pelvis.get(id);
      return p ? [p.x, p.y, p.z] : null;
    },
    follow,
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
  startRoom({
    room,
    role,
    name: params.get('name') || role,
    token: params.get('token') || undefined,
    avatar: avatar !== null && /^\d+$/.test(avatar) ? Number(avatar) : undefined,
  });
} else {
  showJoinForm();
}
