// Walking with the mouse and the arrow keys moves the listener where the room view says it should.
import { describe, it, expect } from 'vitest';
import { roomPointOnPage } from './browser.js';
import { useWalkthrough, readJson, repoPath } from './support.js';

const WALK = 1.4; // m/s, the walking speed the brief and docs promise
const TURN = Math.PI / 2; // rad/s

const { page, errors } = useWalkthrough();

/** @returns {Promise<{x:number, y:number, yaw:number}>} */
const pose = () => page.evaluate(() => { const p = /** @type {any} */ (window).__walkthrough.app.pose; return { x: p.x, y: p.y, yaw: p.yaw }; });
const defaultRoom = readJson(repoPath('scenes/paper-fig2.json'))[0];
/** The default scene's room, as its file says. */
const room = async () => ({ width: defaultRoom.width, length: defaultRoom.length });

/** @param {{width:number, length:number}} r @param {number} x @param {number} y */
const pagePoint = (r, x, y) => roomPointOnPage(page, r, x, y);

/** Signed smallest difference of two angles, rad. */
const angleDiff = (a, b) => Math.atan2(Math.sin(a - b), Math.cos(a - b));

/**
 * Holds a key for about `ms` and returns how long it was really held (as seen from here).
 * @param {string} key
 * @param {number} ms
 */
async function hold(key, ms) {
  const t0 = performance.now();
  await page.keyboard.down(key);
  await page.waitForTimeout(ms);
  await page.keyboard.up(key);
  const held = (performance.now() - t0) / 1000;
  await page.waitForTimeout(100); // the frame that sees the key-up
  return held;
}

describe('dragging the listener on the room view', () => {
  it('puts the listener at the room point under the mouse', async () => {
    const r = await room();
    const start = await pose();
    const from = await pagePoint(r, start.x, start.y);
    const target = { x: 0.7 * r.width, y: 0.6 * r.length };
    const to = await pagePoint(r, target.x, target.y);
    await page.mouse.move(from.px, from.py);
    await page.mouse.down();
    await page.mouse.move(to.px, to.py, { steps: 12 });
    await page.mouse.up();
    const p = await pose();
    const px = 1.5 / to.scale; // a pixel and a half, in metres
    expect(Math.abs(p.x - target.x)).toBeLessThan(px);
    expect(Math.abs(p.y - target.y)).toBeLessThan(px);
    expect(p.yaw).toBeCloseTo(start.yaw, 9); // a drag moves, it does not turn
  });

  it('keeps the listener inside the room when dragged past a wall', async () => {
    const r = await room();
    const start = await pose();
    const from = await pagePoint(r, start.x, start.y);
    const corner = await pagePoint(r, 0, r.length); // top-left corner of the drawn room
    await page.mouse.move(from.px, from.py);
    await page.mouse.down();
    // Beyond the corner, up to the canvas edge and then off the canvas (pointer capture holds).
    await page.mouse.move(corner.px - 20, corner.py - 20, { steps: 10 });
    await page.mouse.move(corner.box.left - 30, corner.box.top - 30, { steps: 4 });
    await page.mouse.up();
    const p = await pose();
    expect(p.x).toBeGreaterThan(0);
    expect(p.x).toBeLessThan(0.1);
    expect(p.y).toBeLessThan(r.length);
    expect(p.y).toBeGreaterThan(r.length - 0.1);
    await expect.poll(() => page.textContent('#status')).toContain(`listener (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) m`);
  });

  it('lets the listener out of the room when that is allowed, and back in when not', async () => {
    const r = await room();
    await page.check('#outside-check');
    const start = await pose();
    const from = await pagePoint(r, start.x, start.y);
    const out = { x: -8 / from.scale, y: start.y }; // 8 px left of the wall, inside the canvas margin
    const to = await pagePoint(r, out.x, out.y);
    await page.mouse.move(from.px, from.py);
    await page.mouse.down();
    await page.mouse.move(to.px, to.py, { steps: 8 });
    await page.mouse.up();
    expect((await pose()).x).toBeLessThan(0);
    await page.uncheck('#outside-check'); // the page pulls the listener back inside at once
    const p = await pose();
    expect(p.x).toBeGreaterThan(0);
    expect(p.x).toBeLessThan(0.1);
  });

  it('puts the listener where a plain click lands (touch friendly)', async () => {
    const r = await room();
    const target = { x: 0.5 * r.width, y: 0.25 * r.length };
    const to = await pagePoint(r, target.x, target.y);
    await page.mouse.click(to.px, to.py);
    const p = await pose();
    expect(Math.abs(p.x - target.x)).toBeLessThan(1.5 / to.scale);
    expect(Math.abs(p.y - target.y)).toBeLessThan(1.5 / to.scale);
  });
});

describe('walking with the arrow keys', () => {
  it('walks forward along the heading at about 1.4 m/s', async () => {
    await page.focus('#room');
    const a = await pose();
    const t = await hold('ArrowUp', 1000);
    const b = await pose();
    const d = Math.hypot(b.x - a.x, b.y - a.y);
    // Frames can be late on a busy machine (fewer metres), never early; key events take a few ms.
    expect(d).toBeGreaterThan(0.5 * WALK * t);
    expect(d).toBeLessThan(1.1 * WALK * t + 0.05);
    expect(Math.abs(angleDiff(Math.atan2(b.y - a.y, b.x - a.x), a.yaw))).toBeLessThan(0.01);
    expect(b.yaw).toBeCloseTo(a.yaw, 9);
  });

  it('turns left (counter-clockwise) with ← and right with →', async () => {
    const a = await pose();
    const tl = await hold('ArrowLeft', 500);
    const b = await pose();
    const left = angleDiff(b.yaw, a.yaw);
    expect(left).toBeGreaterThan(0.5 * TURN * tl);
    expect(left).toBeLessThan(1.1 * TURN * tl + 0.05);
    expect(b.x).toBe(a.x); // turning on the spot
    expect(b.y).toBe(a.y);
    const tr = await hold('ArrowRight', 300);
    const c = await pose();
    const right = angleDiff(c.yaw, b.yaw);
    expect(right).toBeLessThan(-0.5 * TURN * tr);
    expect(right).toBeGreaterThan(-1.1 * TURN * tr - 0.05);
  });

  it('walks along an oblique heading after turning, and ↓ walks backwards', async () => {
    const a = await pose();
    expect(Math.abs(Math.cos(a.yaw))).toBeGreaterThan(0.05); // the previous test left an oblique heading
    await hold('ArrowUp', 400);
    const b = await pose();
    expect(Math.abs(angleDiff(Math.atan2(b.y - a.y, b.x - a.x), a.yaw))).toBeLessThan(0.01);
    await hold('ArrowDown', 300);
    const c = await pose();
    expect(Math.abs(angleDiff(Math.atan2(c.y - b.y, c.x - b.x), a.yaw + Math.PI))).toBeLessThan(0.01);
  });

  it('raised no page errors', () => {
    expect(errors).toEqual([]);
  });
});
