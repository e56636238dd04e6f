// The pilot: third person behind its avatar (the server names it in the welcome), a drag turns
// the view; WASD or the arrows send the held direction relative to the view (`cmd`), again
// every CMD_VIEW_INTERVAL_MS while one is held so the view yaw it carries stays current.

import { ThirdPersonCamera } from '../cameras.js';
import { defineRole } from './role.js';

const CMD_VIEW_INTERVAL_MS = 250; // view-yaw refresh while a command is held

/** The pilot of one room view (see role.js). */
export function createPilot(view) {
  const { conn, input, avatars, stats } = view;
  const eye = new ThirdPersonCamera(view.camera);
  Object.assign(stats, { commands_sent: 0, last_command: 'none' });

  let avatar = null;
  let lastCmd = -Infinity;
  function sendCommand(force) {
    const now = performance.now();
    const command = input.command;
    if (!force && command === stats.last_command && (command === 'none' || now - lastCmd < CMD_VIEW_INTERVAL_MS)) return;
    if (conn.send({ type: 'cmd', seq: conn.nextSeq(), command, view_yaw_rad: eye.yaw })) {
      lastCmd = now;
      stats.last_command = command;
      ++stats.commands_sent;
    }
  }

  return defineRole({
    name: 'pilot',
    get avatar() {
      return avatar;
    },
    join(welcome) {
      avatar = welcome.avatar ?? null;
      sendCommand(true);
    },
    command() {
      sendCommand(false);
    },
    update(dtS) {
      eye.update(dtS, input, avatar !== null ? avatars.pelvis.get(avatar) : null);
      if (input.command !== 'none') sendCommand(false);
    },
    hudText() {
      return `avatar #${avatar ?? '-'}, command ${stats.last_command}`;
    },
    viewYaw() {
      return eye.yaw;
    },
  });
}
