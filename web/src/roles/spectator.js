// The spectator: an orbit camera; a click on an avatar follows it and subscribes to its motion
// tree (drawn by the overlay, counted in the tree panel) and draws its neighbours' predicted
// boxes (neighbourOverlay.js, their number in the tree panel), Esc stops. The subscription is
// renewed on every welcome, and following stops when the avatar leaves the room. `view.follow`
// (the page's ?follow=ID) is followed as soon as that avatar is in the room.

import { OrbitCamera } from '../cameras.js';
import { MAX_TREE_NODES, TREE_HZ } from '../overlay.js';
import { defineRole } from './role.js';

/** The spectator of one room view (see role.js). */
export function createSpectator(view) {
  const { conn, room, hud, avatars, overlay, neighbours, stats, camera, canvas } = view;
  const orbit = new OrbitCamera(camera, canvas);
  Object.assign(stats, { trees: 0 });

  let following = null;
  let pending = view.follow ?? null;  // to follow once it is in the room
  function subscribeTree(id) {
    conn.send({ type: 'sub_tree', avatar: id, rate_hz: id === null ? 0 : TREE_HZ, max_nodes: MAX_TREE_NODES });
  }
  /** Follows avatar `id` and watches its tree, or stops (null). */
  function follow(id) {
    if (following !== null && following !== id) {
      conn.send({ type: 'sub_tree', avatar: following, rate_hz: 0, max_nodes: 1 });
    }
    following = id;
    avatars.selected = id;
    overlay.hide();
    hud.tree(null, null);
    if (id === null) {
      neighbours.hide();
    } else {
      neighbours.show(id);
      subscribeTree(id);
    }
  }

  return defineRole({
    name: 'spectator',
    get following() {
      return following;
    },
    follow,
    join() {
      if (following !== null) subscribeTree(following);
    },
    place(spot) {
      orbit.place(spot);
    },
    message(m) {
      if (m.type !== 'tree' || m.avatar !== following) return;
      ++stats.trees;
      hud.tree(m.avatar, overlay.show(m), neighbours);
    },
    click(x, y) {
      const rect = canvas.getBoundingClientRect();
      const ndcX = ((x - rect.left) / rect.width) * 2 - 1;
      const ndcY = -((y - rect.top) / rect.height) * 2 + 1;
      const id = avatars.pick(camera, ndcX, ndcY);
      if (id !== null) follow(id);
    },
    key(code) {
      if (code === 'Escape') follow(null);
    },
    update() {
      if (pending !== null && room.avatars.has(pending)) {
        follow(pending);
        pending = null;
      }
      if (following !== null && !room.avatars.has(following)) follow(null);
      orbit.update(following !== null ? avatars.pelvis.get(following) : null);
    },
    hudText() {
      return following === null ? 'click an avatar to follow it' : `following #${following} (Esc: stop)`;
    },
  });
}
