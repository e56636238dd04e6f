// The motion-tree overlay of one followed avatar (the `tree` debug messages): nodes in the
// world at their start positions coloured by priority (their term of Figure 6.6), dead nodes
// marked, edges to their parents, the best path highlighted, and the counters the message
// carries.

import * as THREE from 'three';

/** Largest tree the overlay subscribes to and draws (the protocol's cap). */
export const MAX_TREE_NODES = 512;
/** Subscription rate (Hz). */
export const TREE_HZ = 5;
const NODE_Y_M = 0.06;
const BEST_Y_M = 0.1;

/** Priority colour: low blue, middle green, high red (t in [0, 1]). */
export function priorityColour(t, out) {
  return out.setHSL((1 - Math.max(0, Math.min(1, t))) * 0.66, 0.9, 0.5);
}

/** Counters of the last tree message, as shown: what the message carries. */
export function treeCounters(tree) {
  let dead = 0;
  let horizon = 0;
  let lo = Infinity;
  let hi = -Infinity;
  for (const n of tree.nodes) {
    if (n.dead) ++dead;
    lo = Math.min(lo, n.priority);
    hi = Math.max(hi, n.priority);
  }
  for (const i of tree.best_path) horizon = Math.max(horizon, tree.nodes[i].start_offset_ms);
  return {
    total_nodes: tree.total_nodes,
    last_remaining: tree.last_remaining,
    last_deleted: tree.last_deleted,
    last_expansions: tree.last_expansions,
    expansions_since_commit: tree.expansions_since_commit,
    budget_nodes: tree.budget_nodes,
    nodes_shown: tree.nodes.length,
    dead_shown: dead,
    best_depth: Math.max(0, tree.best_path.length - 1),
    best_horizon_s: horizon / 1000,
    priority_min: tree.nodes.length ? lo : 0,
    priority_max: tree.nodes.length ? hi : 0,
  };
}

/** The overlay's 3D part (nodes, edges, best path) in the scene. */
export class TreeOverlay {
  constructor(scene) {
    this.m_nodes = new THREE.InstancedMesh(new THREE.OctahedronGeometry(0.09),
      new THREE.MeshBasicMaterial({ depthTest: false, transparent: true }), MAX_TREE_NODES);
    this.m_nodes.renderOrder = 3;
    this.m_nodes.frustumCulled = false;
    this.m_nodes.setColorAt(0, new THREE.Color());
    this.m_dead = new THREE.InstancedMesh(new THREE.BoxGeometry(0.22, 0.04, 0.04),
      new THREE.MeshBasicMaterial({ color: 0x000000, depthTest: false }), 2 * MAX_TREE_NODES);
    this.m_dead.renderOrder = 4;
    this.m_dead.frustumCulled = false;
    this.m_edgeBuffer = new Float32Array(MAX_TREE_NODES * 6);
    const edges = new THREE.BufferGeometry();
    edges.setAttribute('position', new THREE.BufferAttribute(this.m_edgeBuffer, 3));
    this.m_edges = new THREE.LineSegments(edges,
      new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.35, depthTest: false }));
    this.m_edges.frustumCulled = false;
    this.m_bestBuffer = new Float32Array(MAX_TREE_NODES * 3);
    const best = new THREE.BufferGeometry();
    best.setAttribute('position', new THREE.BufferAttribute(this.m_bestBuffer, 3));
    this.m_best = new THREE.Line(best, new THREE.LineBasicMaterial({ color: 0xffff00, depthTest: false }));
    this.m_best.renderOrder = 5;
    this.m_best.frustumCulled = false;
    this.m_group = new THREE.Group();
    this.m_group.add(this.m_edges, this.m_nodes, this.m_dead, this.m_best);
    this.m_group.visible = false;
    scene.add(this.m_group);
    this.m_matrix = new THREE.Matrix4();
    this.m_q = new THREE.Quaternion();
    this.m_v = new THREE.Vector3();
    this.m_s = new THREE.Vector3(1, 1, 1);
    this.m_colour = new THREE.Color();
    /** The last tree message drawn, or null. */
    this.tree = null;
  }

  /** Hides the overlay. */
  hide() {
    this.m_group.visible = false;
    this.tree = null;
  }

  /** Draws a decoded `tree` message (meaning form). */
  show(tree) {
    this.tree = tree;
    const nodes = tree.nodes;
    const counters = treeCounters(tree);
    const span = counters.priority_max - counters.priority_min || 1;
    let dead = 0;
    for (let i = 0; i < nodes.length && i < MAX_TREE_NODES; ++i) {
      const n = nodes[i];
      this.m_matrix.makeTranslation(n.x_m, NODE_Y_M, n.z_m);
      this.m_nodes.setMatrixAt(i, this.m_matrix);
      this.m_nodes.setColorAt(i, priorityColour((n.priority - counters.priority_min) / span, this.m_colour));
      if (n.dead) {
        // An X over a dead node.
        for (const angle of [Math.PI / 4, -Math.PI / 4]) {
          this.m_q.setFromAxisAngle(this.m_v.set(0, 1, 0), angle);
          this.m_v.set(n.x_m, NODE_Y_M + 0.02, n.z_m);
          this.m_matrix.compose(this.m_v, this.m_q, this.m_s);
          this.m_dead.setMatrixAt(dead++, this.m_matrix);
        }
      }
      const parent = n.parent >= 0 ? nodes[n.parent] : n;
      const o = 6 * i;
      this.m_edgeBuffer[o] = parent.x_m;
      this.m_edgeBuffer[o + 1] = NODE_Y_M;
      this.m_edgeBuffer[o + 2] = parent.z_m;
      this.m_edgeBuffer[o + 3] = n.x_m;
      this.m_edgeBuffer[o + 4] = NODE_Y_M;
      this.m_edgeBuffer[o + 5] = n.z_m;
    }
    const count = Math.min(nodes.length, MAX_TREE_NODES);
    this.m_nodes.count = count;
    this.m_dead.count = dead;
    this.m_nodes.instanceMatrix.needsUpdate = true;
    this.m_nodes.instanceColor.needsUpdate = true;
    this.m_dead.instanceMatrix.needsUpdate = true;
    this.m_edges.geometry.setDrawRange(0, 2 * count);
    this.m_edges.geometry.attributes.position.needsUpdate = true;
    const path = tree.best_path;
    for (let k = 0; k < path.length; ++k) {
      const n = nodes[path[k]];
      this.m_bestBuffer[3 * k] = n.x_m;
      this.m_bestBuffer[3 * k + 1] = BEST_Y_M;
      this.m_bestBuffer[3 * k + 2] = n.z_m;
    }
    this.m_best.geometry.setDrawRange(0, path.length);
    this.m_best.geometry.attributes.position.needsUpdate = true;
    this.m_group.visible = true;
    return counters;
  }
}
