import { describe, it, expect } from 'vitest';
import { wrapAngle, constrainPose, stepPose, WALK_SPEED, TURN_RATE, WALL_MARGIN } from '../../src/ui/navigation.js';
import { fitRoom, toCanvas, toRoom } from '../../src/ui/viewTransform.js';

const room = { width: 4.5, length: 5.5, height: 4 };
const pose = (o = {}) => ({ x: 2, y: 1, z: 1.6, yaw: Math.PI / 2, pitch: 0, roll: 0, ...o });

describe('navigation', () => {
  it('wraps angles into (-pi, pi]', () => {
    expect(wrapAngle(3 * Math.PI)).toBeCloseTo(Math.PI, 12);
    expect(wrapAngle(-Math.PI)).toBeCloseTo(Math.PI, 12);
    expect(wrapAngle(Math.PI / 2 + 4 * Math.PI)).toBeCloseTo(Math.PI / 2, 12);
    expect(wrapAngle(-0.25)).toBeCloseTo(-0.25, 12);
  });

  it('the up arrow walks along the view direction at the walking speed', () => {
    // Facing +y (yaw 90 deg): one second forward moves WALK_SPEED metres in +y only.
    const p = stepPose(pose(), { forward: 1, turn: 0 }, 1);
    expect(p.x).toBeCloseTo(2, 12);
    expect(p.y).toBeCloseTo(1 + WALK_SPEED, 12);
    // Facing +x after turning right by 90 deg (clockwise seen from above).
    const q = stepPose(pose(), { forward: 0, turn: -1 }, (Math.PI / 2) / TURN_RATE);
    expect(q.yaw).toBeCloseTo(0, 12);
    const r = stepPose(q, { forward: -1, turn: 0 }, 0.5);
    expect(r.x).toBeCloseTo(2 - WALK_SPEED / 2, 12);
  });

  it('keeps the listener inside the room unless leaving is allowed', () => {
    const out = pose({ x: -3, y: 99, z: 10 });
    const c = constrainPose(out, room, false);
    expect(c.x).toBe(WALL_MARGIN);
    expect(c.y).toBe(room.length - WALL_MARGIN);
    expect(c.z).toBe(room.height - WALL_MARGIN);
    const free = constrainPose(out, room, true);
    expect([free.x, free.y, free.z]).toEqual([-3, 99, 10]);
  });

  it('never passes NaN on: non-finite values fall back to finite ones', () => {
    const c = constrainPose(pose({ x: NaN, y: Infinity, yaw: NaN, pitch: -Infinity }), room, false);
    for (const v of Object.values(c)) expect(Number.isFinite(v)).toBe(true);
  });
});

describe('view transform', () => {
  it('keeps the room to scale, centred, y pointing up', () => {
    const t = fitRoom(room, 800, 600, 20);
    // The limiting side is the length: (600 - 40) / 5.5 px per metre.
    expect(t.scale).toBeCloseTo(560 / 5.5, 10);
    const [x0, y0] = toCanvas(t, 0, 0);
    const [x1, y1] = toCanvas(t, room.width, room.length);
    expect(y1).toBeLessThan(y0); // +y is up on screen
    expect((x0 + x1) / 2).toBeCloseTo(400, 10);
    expect((y0 + y1) / 2).toBeCloseTo(300, 10);
    expect(x1 - x0).toBeCloseTo(room.width * t.scale, 10);
  });

  it('toRoom inverts toCanvas', () => {
    const t = fitRoom(room, 640, 480);
    const [px, py] = toCanvas(t, 1.25, 3.5);
    const [x, y] = toRoom(t, px, py);
    expect(x).toBeCloseTo(1.25, 12);
    expect(y).toBeCloseTo(3.5, 12);
  });
});
