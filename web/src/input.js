// Keyboard and mouse: held keys, mouse-look deltas (with pointer lock when the browser grants
// it), clicks. The views read it each frame; it never talks to the network itself.

/** Keys that move (WASD and arrows), by KeyboardEvent.code, to a direction name. */
export const MOVE_KEYS = Object.freeze({
  KeyW: 'forward', ArrowUp: 'forward',
  KeyS: 'back', ArrowDown: 'back',
  KeyA: 'left', ArrowLeft: 'left',
  KeyD: 'right', ArrowRight: 'right',
});

/** The command held, from the set of held direction names: the most recently pressed wins. */
export function heldCommand(held) {
  return held.length ? held[held.length - 1] : 'none';
}

/** Keyboard and mouse state of one page. */
export class Input extends EventTarget {
  /** @param {HTMLElement} element the canvas (pointer lock target, clicks). */
  constructor(element) {
    super();
    this.m_element = element;
    /** Direction names held, in press order. */
    this.held = [];
    /** Mouse movement (pixels) since the last take(). */
    this.dx = 0;
    this.dy = 0;
    /** True while the left button is down over the canvas without pointer lock (drag-look). */
    this.dragging = false;
    /** Whether mouse look is wanted (shooter): clicks request pointer lock. */
    this.wantLock = false;
    window.addEventListener('keydown', (e) => {
      const dir = MOVE_KEYS[e.code];
      if (!dir || e.target instanceof HTMLInputElement) return;
      e.preventDefault();
      if (!this.held.includes(dir)) {
        this.held.push(dir);
        this.dispatchEvent(new Event('command'));
      }
    });
    window.addEventListener('keyup', (e) => {
      const dir = MOVE_KEYS[e.code];
      if (!dir) return;
      const i = this.held.indexOf(dir);
      if (i >= 0) {
        this.held.splice(i, 1);
        this.dispatchEvent(new Event('command'));
      }
    });
    window.addEventListener('blur', () => {
      if (this.held.length) {
        this.held.length = 0;
        this.dispatchEvent(new Event('command'));
      }
    });
    element.addEventListener('mousedown', (e) => {
      if (e.button !== 0) return;
      if (this.wantLock && document.pointerLockElement !== element && element.requestPointerLock) {
        try {
          const p = element.requestPointerLock();
          if (p && p.catch) p.catch(() => {});
        } catch (err) {
          // Pointer lock refused (headless, iframe): drag-look still works.
        }
      }
      this.dragging = document.pointerLockElement !== element;
      this.dispatchEvent(new CustomEvent('click', { detail: { x: e.clientX, y: e.clientY } }));
    });
    window.addEventListener('mouseup', () => {
      this.dragging = false;
    });
    window.addEventListener('mousemove', (e) => {
      if (document.pointerLockElement === element || this.dragging) {
        this.dx += e.movementX || 0;
        this.dy += e.movementY || 0;
      }
    });
  }

  /** The command held now (none/forward/left/right/back). */
  get command() {
    return heldCommand(this.held);
  }

  /** Whether a direction is held. */
  isHeld(direction) {
    return this.held.includes(direction);
  }

  /** Takes the accumulated mouse movement into out {dx, dy} and resets it. */
  take(out) {
    out.dx = this.dx;
    out.dy = this.dy;
    this.dx = 0;
    this.dy = 0;
    return out;
  }
}
