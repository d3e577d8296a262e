// Orbit and fly camera over one set of numbers (target, distance, yaw, pitch), so switching
// mode keeps the view and the URL holds either exactly.
//   orbit: drag rotates round the target, right/shift/two-finger drag pans, wheel/pinch zooms;
//   fly:   drag looks around (the eye stays), wheel/pinch moves forward;
//   both:  WASD / arrows move, Q/E (or PageDown/PageUp) down/up, Shift 4x faster.

import { mat4 } from 'gl-matrix';

/**
 * @param {Record<string, any>} s state holding cam, target, dist, yaw, pitch
 * @returns {{eye: number[], forward: number[], right: number[], up: number[]}}
 */
export function cameraFrame(s) {
  const cp = Math.cos(s.pitch), f = [Math.sin(s.yaw) * cp, Math.sin(s.pitch), -Math.cos(s.yaw) * cp];
  const right = [Math.cos(s.yaw), 0, Math.sin(s.yaw)];
  const up = [right[1] * f[2] - right[2] * f[1], right[2] * f[0] - right[0] * f[2], right[0] * f[1] - right[1] * f[0]];
  const eye = [0, 1, 2].map((k) => s.target[k] - f[k] * s.dist);
  return { eye, forward: f, right, up };
}

/**
 * @param {Record<string, any>} s @param {number} aspect @param {{near: number, far: number}} clip
 */
export function cameraMatrices(s, aspect, clip) {
  const { eye, forward } = cameraFrame(s);
  const view = mat4.lookAt(mat4.create(), eye, [eye[0] + forward[0], eye[1] + forward[1], eye[2] + forward[2]], [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), (s.fov * Math.PI) / 180, aspect, clip.near, clip.far);
  const viewProj = mat4.multiply(mat4.create(), projection, view);
  return { eye, view, projection, viewProj };
}

const KEYS = {
  KeyW: [0, 0, 1], ArrowUp: [0, 0, 1], KeyS: [0, 0, -1], ArrowDown: [0, 0, -1], KeyA: [-1, 0, 0], ArrowLeft: [-1, 0, 0],
  KeyD: [1, 0, 0], ArrowRight: [1, 0, 0], KeyE: [0, 1, 0], PageUp: [0, 1, 0], KeyQ: [0, -1, 0], PageDown: [0, -1, 0],
};

/**
 * Attach controls to the canvas. They change `s` in place and call `changed()`; `step(dt)` moves
 * by the held keys and returns whether anything moved.
 * @param {HTMLCanvasElement} canvas @param {Record<string, any>} s @param {() => void} changed
 */
export function attachCamera(canvas, s, changed) {
  /** @type {Map<number, {x: number, y: number, button: number, shift: boolean}>} */ const pointers = new Map();
  /** @type {Set<string>} */ const held = new Set();
  let pinch = 0, pinchMid = [0, 0];

  /** Rotate: orbit round the target, or look around from the eye (fly). @param {number} dx @param {number} dy */
  function rotate(dx, dy) {
    const eye = cameraFrame(s).eye;
    s.yaw += dx * 0.005;
    s.pitch = Math.max(-1.55, Math.min(1.55, s.pitch - dy * 0.005));
    if (s.cam === 'fly') { const f = cameraFrame(s).forward; s.target = [0, 1, 2].map((k) => eye[k] + f[k] * s.dist); }
  }
  /** Pan the target (and the eye) in the view plane. @param {number} dx @param {number} dy */
  function pan(dx, dy) {
    const { right, up } = cameraFrame(s);
    const k = (s.cam === 'orbit' ? s.dist : 5) * 0.0015;
    s.target = [0, 1, 2].map((i) => s.target[i] - right[i] * dx * k + up[i] * dy * k);
  }
  /** Zoom (orbit: distance) or move forward (fly). @param {number} amount > 0: closer */
  function zoom(amount) {
    if (s.cam === 'orbit') { s.dist = Math.max(0.05, Math.min(1000, s.dist * Math.exp(-amount))); return; }
    const f = cameraFrame(s).forward;
    s.target = [0, 1, 2].map((k) => s.target[k] + f[k] * amount * 4);
  }

  canvas.style.touchAction = 'none';
  canvas.tabIndex = 0;
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    canvas.focus();
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY, button: e.button, shift: e.shiftKey });
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      pinch = Math.hypot(a.x - b.x, a.y - b.y);
      pinchMid = [(a.x + b.x) / 2, (a.y + b.y) / 2];
    }
  });
  canvas.addEventListener('pointermove', (e) => {
    const p = pointers.get(e.pointerId);
    if (!p) return;
    const dx = e.clientX - p.x, dy = e.clientY - p.y;
    p.x = e.clientX; p.y = e.clientY;
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a.x - b.x, a.y - b.y), mid = [(a.x + b.x) / 2, (a.y + b.y) / 2];
      if (pinch > 0) zoom(Math.log(d / pinch));
      pan(mid[0] - pinchMid[0], mid[1] - pinchMid[1]);
      pinch = d; pinchMid = mid;
    } else if (p.button === 2 || p.button === 1 || p.shift) pan(dx, dy);
    else rotate(dx, dy);
    changed();
  });
  const up = (/** @type {PointerEvent} */ e) => { pointers.delete(e.pointerId); pinch = 0; };
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', (e) => { e.preventDefault(); zoom(-e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015)); changed(); }, { passive: false });
  window.addEventListener('keydown', (e) => {
    if (!(e.code in KEYS) || (e.target instanceof HTMLElement && e.target.closest('input, select, textarea'))) return;
    held.add(e.code);
    if (e.shiftKey) held.add('Shift');
    e.preventDefault();
  });
  window.addEventListener('keyup', (e) => { held.delete(e.code); if (!e.shiftKey) held.delete('Shift'); });
  window.addEventListener('blur', () => held.clear());

  return {
    /** @param {number} dt seconds @returns {boolean} moved */
    step(dt) {
      const m = [0, 0, 0];
      for (const k of held) { const v = /** @type {any} */ (KEYS)[k]; if (v) for (let i = 0; i < 3; i++) m[i] += v[i]; }
      if (!m[0] && !m[1] && !m[2]) return false;
      const { forward, right } = cameraFrame(s);
      const speed = (s.cam === 'orbit' ? Math.max(2, s.dist) : 6) * dt * (held.has('Shift') ? 4 : 1);
      // orbit moves the target over the ground; fly moves along the view direction
      const fwd = s.cam === 'orbit' ? [forward[0], 0, forward[2]] : forward;
      const fl = Math.hypot(fwd[0], fwd[1], fwd[2]) || 1;
      s.target = [0, 1, 2].map((k) => s.target[k] + speed * (m[2] * fwd[k] / fl + m[0] * right[k] + (k === 1 ? m[1] : 0)));
      changed();
      return true;
    },
    get moving() { return held.size > 0 || pointers.size > 0; },
  };
}
