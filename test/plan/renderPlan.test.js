import { describe, it, expect } from 'vitest';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { mono, array4, scene, settings } from '../acoustics/sceneFixtures.js';

const objects = [mono('obj1', { nfc: true }), array4('obj2', { nfc: true }), mono('obj3', { url: 'https://x.test/obj1.wav' })];

describe('makeRenderPlan: structure', () => {
  it.each([[0, 1], [1, 7], [2, 25]])('image order %d: %d paths per speaker', (imageOrder, per) => {
    const plan = makeRenderPlan(scene(objects), settings({ imageOrder }));
    expect(plan.speakers).toHaveLength(6);
    expect(plan.paths).toHaveLength(6 * per);
    expect(plan.paths.filter((p) => p.order === 0)).toHaveLength(6);
  });

  it('channels follow the type and order', () => {
    expect(makeRenderPlan(scene(objects), settings({ type: '3D', order: 4 })).channels).toBe(25);
    expect(makeRenderPlan(scene(objects), settings({ type: '2D', order: 7 })).channels).toBe(15);
    expect(makeRenderPlan(scene(objects), settings({ type: 'mixed', order: 4 })).channels).toBe(10);
  });

  it('low-pass only on reflected paths: 8 kHz first order, 4 kHz second order', () => {
    const plan = makeRenderPlan(scene(objects), settings({ imageOrder: 2 }));
    for (const p of plan.paths) expect(p.lowpassHz).toBe([null, 8000, 4000][p.order]);
  });

  it('NFC where the object asks for it and settings.nfc is on, on every path of that object', () => {
    const on = makeRenderPlan(scene(objects), settings({ nfc: true, imageOrder: 1 }));
    for (const p of on.paths) expect(p.nfc).toBe(on.speakers[p.speakerIndex].objectId !== 'obj3');
    const off = makeRenderPlan(scene(objects), settings({ nfc: false, imageOrder: 1 }));
    expect(off.paths.some((p) => p.nfc)).toBe(false);
  });

  it('path ids are unique and name speaker and walls', () => {
    const plan = makeRenderPlan(scene(objects), settings({ imageOrder: 2 }));
    const ids = plan.paths.map((p) => p.id);
    expect(new Set(ids).size).toBe(ids.length);
    expect(ids).toContain('obj1');
    expect(ids).toContain('obj2.s3@x0-x1');
  });

  it('one buffer per file even when objects share it', () => {
    const plan = makeRenderPlan(scene(objects), settings());
    expect(plan.buffers).toEqual([{ url: 'https://x.test/obj1.wav', channels: 1 }, { url: 'https://x.test/obj2.ogg', channels: 4 }]);
  });

  it('is deeply frozen, so the per-plan cache of computeFrame cannot go stale', () => {
    const plan = makeRenderPlan(scene(objects), settings());
    expect(Object.isFrozen(plan)).toBe(true);
    expect(Object.isFrozen(plan.paths[3].position)).toBe(true);
    expect(Object.isFrozen(plan.speakers[0])).toBe(true);
  });

  it('does not freeze or alias the caller\'s scene', () => {
    const sc = scene(objects);
    const plan = makeRenderPlan(sc, settings());
    expect(Object.isFrozen(sc.room)).toBe(false);
    expect(plan.room).not.toBe(sc.room);
  });
});

describe('makeRenderPlan: maxDelay', () => {
  // Brute force: the longest path over a grid of listener positions covering the room.
  const longestOverRoom = (plan) => {
    const { width: W, length: L, height: H } = plan.room;
    let m = 0;
    for (let i = 0; i <= 10; i++) for (let j = 0; j <= 10; j++) for (let k = 0; k <= 4; k++) {
      const x = (W * i) / 10, y = (L * j) / 10, z = (H * k) / 4;
      for (const p of plan.paths) m = Math.max(m, Math.hypot(p.position.x - x, p.position.y - y, p.position.z - z));
    }
    return m;
  };

  it.each([0, 1, 2])('covers every path a listener inside the room can hear, with the documented margin (image order %d)', (imageOrder) => {
    const plan = makeRenderPlan(scene(objects), settings({ imageOrder }));
    const longest = longestOverRoom(plan);
    expect(plan.maxDelay).toBeGreaterThanOrEqual(longest / 343);
    // The documented floor: never below the room diagonal (it decides at image order 0 here).
    const floor = Math.hypot(10, 8, 3);
    expect(plan.maxDelay).toBeCloseTo((Math.max(longest, floor) / 343) * 1.1 + 0.01, 12);
  });

  it('grows with the image order and never goes below the room diagonal', () => {
    const d = [0, 1, 2].map((imageOrder) => makeRenderPlan(scene(objects), settings({ imageOrder })).maxDelay);
    expect(d[1]).toBeGreaterThan(d[0]);
    expect(d[2]).toBeGreaterThan(d[1]);
    const empty = makeRenderPlan(scene([]), settings());
    expect(empty.maxDelay).toBeCloseTo((Math.hypot(10, 8, 3) / 343) * 1.1 + 0.01, 14);
  });

  it('stays below Web Audio\'s 180 s limit in a huge room', () => {
    const plan = makeRenderPlan(scene([mono('obj1', { position: { x: 1, y: 1, z: 1 } })], { width: 9000, length: 9000, height: 100 }), settings());
    expect(plan.maxDelay).toBeLessThan(180);
  });
});

describe('makeRenderPlan: bad input', () => {
  it('reports bad settings and scenes clearly', () => {
    expect(() => makeRenderPlan(scene(objects), settings({ type: '3D', order: 5 }))).toThrow(/3D Ambisonics needs an integer order 0..4, got 5/);
    expect(() => makeRenderPlan(/** @type {any} */ ({ objects: [] }), settings())).toThrow(/normalised scene with a room/);
    expect(() => makeRenderPlan(scene(objects, { height: -1 }), settings())).toThrow(/room.height must be a positive/);
  });
});
