// Walking input: pointer (mouse, touch, pen) on the room view and the arrow keys.

/**
 * Mouse and touch on the room view: drag the head, tap to go somewhere, hover for names.
 * @param {any} app the App
 */
export function bindCanvasInput(app) {
  const el = app.canvas.canvas;
  let dragging = false;
  const local = (e) => { const r = el.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  el.addEventListener('pointerdown', (e) => {
    const [px, py] = local(e);
    if (!app.scene) return;
    // A press on the head grabs it; a press elsewhere moves the listener there (touch friendly).
    dragging = true;
    el.setPointerCapture(e.pointerId);
    if (!app.canvas.isOnListener(app.pose, px, py)) {
      const [x, y] = app.canvas.toRoom(px, py);
      app.movePose({ x, y });
    }
  });
  el.addEventListener('pointermove', (e) => {
    const [px, py] = local(e);
    if (dragging) {
      const [x, y] = app.canvas.toRoom(px, py);
      app.movePose({ x, y });
    } else if (app.plan) {
      const h = app.canvas.speakerAt(app.canvasModel(), px, py);
      if (h !== app.hover) { app.hover = h; app.dirty = true; }
    }
  });
  const end = () => { dragging = false; };
  el.addEventListener('pointerup', end);
  el.addEventListener('pointercancel', end);
  el.addEventListener('pointerleave', () => { if (app.hover !== -1) { app.hover = -1; app.dirty = true; } });
  new ResizeObserver(() => { app.canvas.resize(); app.dirty = true; }).observe(el);
}

/**
 * Held arrow keys walk and turn (the frame loop integrates them); form fields keep their keys.
 * @param {any} app the App
 */
export function bindWalkKeys(app) {
  const map = { ArrowUp: ['forward', 1], ArrowDown: ['forward', -1], ArrowLeft: ['turn', 1], ArrowRight: ['turn', -1] };
  const held = new Set();
  const update = () => {
    app.keys.forward = (held.has('ArrowUp') ? 1 : 0) - (held.has('ArrowDown') ? 1 : 0);
    app.keys.turn = (held.has('ArrowLeft') ? 1 : 0) - (held.has('ArrowRight') ? 1 : 0);
  };
  const target = app.doc.defaultView;
  target.addEventListener('keydown', (e) => {
    const tag = /** @type {HTMLElement} */ (e.target).tagName;
    if (!map[e.key] || tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA') return;
    e.preventDefault();
    held.add(e.key);
    update();
  });
  target.addEventListener('keyup', (e) => { if (held.delete(e.key)) update(); });
  target.addEventListener('blur', () => { held.clear(); update(); });
}
