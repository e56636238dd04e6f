// The shape every role of the page has (shooter, pilot, spectator). The room view builds the
// parts all roles share (connection, room state, scene, input, HUD) and calls its role's parts;
// a role module exports one factory, createNAME(view), returning defineRole({...}).
//
// view, what a factory is given: {conn, room, input, hud, stats, camera, canvas, avatars,
// overlay, neighbours, player, follow}; overlay is the motion-tree overlay (overlay.js) and
// neighbours the followed avatar's neighbours' predicted boxes (neighbourOverlay.js: the role
// shows and hides them, the view updates them each frame while shown); player is a getter (our
// player id, 0 before the first welcome), stats the page's counters, to which a role adds its
// own, and follow the avatar the page's ?follow= names (a spectator follows it; undefined when
// none).

const nothing = () => {};

/**
 * The parts of a role, each optional (a missing one does nothing):
 * - name: the role's protocol name.
 * - join(welcome): on every welcome, the first and each after a reconnect.
 * - place(spot, bounds): once, when the scene has loaded: its first camera spot
 *   {position, look_at} and its bounds {min: [x, z], max: [x, z]}.
 * - message(m): a server message the view does not handle itself (keyframe, events, error).
 * - click(x, y): the left button went down on the canvas, at client pixels (x, y).
 * - key(code): a key went down (KeyboardEvent.code).
 * - command(): the held direction changed (input.command).
 * - update(dtS): each frame before drawing, dtS seconds after the last.
 * - hudText(): the role's own HUD line.
 * - avatar, following (read-only): the avatar piloted and the avatar followed, or null.
 * - viewYaw(): the view yaw (radians), 0 for a view without one.
 */
const NONE = Object.freeze({
  name: '', join: nothing, place: nothing, message: nothing, click: nothing, key: nothing, command: nothing,
  update: nothing, hudText: () => '', avatar: null, following: null, viewYaw: () => 0,
});

/** A role from its parts (getters kept as getters), the missing ones filled with NONE's. */
export function defineRole(parts) {
  const role = { ...NONE };
  Object.defineProperties(role, Object.getOwnPropertyDescriptors(parts));
  return role;
}
