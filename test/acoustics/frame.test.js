import { describe, it, expect } from 'vitest';
import { computeFrame, createFrameParams } from '../../src/acoustics/frame.js';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { mono, array4, scene, settings } from './sceneFixtures.js';

const D = Math.PI / 180;
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const pose = (over = {}) => ({ x: 2, y: 2, z: 1.6, yaw: 90 * D, pitch: 0, roll: 0, ...over });
const FIELDS = ['distance', 'delay', 'distGain', 'dirGain', 'gain', 'azimuth', 'elevation', 'headAzimuth', 'headElevation', 'nearField', 'nfcDistance'];
const allFinite = (f) => FIELDS.every((k) => f[k].every(Number.isFinite));

// Source at (5, 6, 1.6) facing −x, cardioid; listener at (2, 2, 1.6): a 3-4-5 triangle.
const src = mono('obj1', { orientation: { azim: 180, elev: 0 }, directivity: 0.5, gain: 0.8 });
const direct = makeRenderPlan(scene([src]), settings({ imageOrder: 0 }));

describe('computeFrame: direct path', () => {
  const f = computeFrame(direct, pose());

  it('distance, delay (eq. 7) and distance gain (eq. 6) of a 3-4-5 path', () => {
    expect(f.distance[0]).toBeCloseTo(5, 14);
    expect(f.nfcDistance[0]).toBeCloseTo(5, 14);
    expect(f.delay[0]).toBeCloseTo(5 / 343, 15);
    expect(f.distGain[0]).toBeCloseTo(Math.pow(5, -1.4), 14);
  });

  it('directivity uses the angle between the facing and the speaker→listener direction (eq. 5)', () => {
    // facing (−1,0,0) · (−3,−4,0)/5 = 0.6; cardioid 0.5 + 0.5·0.6
    expect(f.dirGain[0]).toBeCloseTo(0.8, 14);
    expect(f.gain[0]).toBeCloseTo(0.8 * Math.pow(5, -1.4) * 0.8, 14);
  });

  it('world direction listener→source and the head-relative one for yaw 90°', () => {
    expect(f.azimuth[0]).toBeCloseTo(Math.atan2(4, 3), 14);
    expect(f.elevation[0]).toBeCloseTo(0, 14);
    expect(f.headAzimuth[0]).toBeCloseTo(Math.atan2(4, 3) - Math.PI / 2, 14);
    expect(f.headElevation[0]).toBeCloseTo(0, 14);
    expect(f.nearField[0]).toBe(1);
  });

  it('head elevation follows pitch: nose down by 20° lifts a level source by 20°', () => {
    const g = computeFrame(direct, pose({ yaw: Math.atan2(4, 3), pitch: 20 * D }));
    expect(g.headAzimuth[0]).toBeCloseTo(0, 12);
    expect(g.headElevation[0]).toBeCloseTo(20 * D, 12);
    expect(g.azimuth[0]).toBeCloseTo(Math.atan2(4, 3), 14);
  });

  it('with yaw only, head azimuth = world azimuth − yaw for any yaw', () => {
    for (const yaw of [-3, -1, 0, 0.4, 2, 3.1]) {
      const g = computeFrame(direct, pose({ yaw }));
      expect(g.headAzimuth[0]).toBeCloseTo(wrap(Math.atan2(4, 3) - yaw), 12);
    }
  });

  it('near 1 m the distance law uses g0; near the speaker the directional weight fades', () => {
    const arr = makeRenderPlan(scene([array4('obj1', { center: { x: 5, y: 5, z: 1.6 }, distGain: { a: 1.4, g0: 0.1 } })]), settings({ imageOrder: 0 }));
    // speaker 1 sits at (5.5, 5, 1.6); listener 0.25 m in front of it along +x.
    const g = computeFrame(arr, pose({ x: 5.75, y: 5 }));
    expect(g.distance[0]).toBeCloseTo(0.25, 14);
    expect(g.distGain[0]).toBeCloseTo(0.1 + 0.9 * 0.25, 14);
    expect(g.nearField[0]).toBeCloseTo(0.5, 14); // smoothstep(½)
    expect(g.dirGain[0]).toBeCloseTo(1, 14); // on axis of a cardioid
  });
});

describe('computeFrame: image paths', () => {
  const plan = makeRenderPlan(scene([mono('obj1', { orientation: { azim: 200, elev: -30 }, directivity: 0.3 })]), settings({ imageOrder: 1 }));
  const L = { x: 2, y: 2, z: 1.6 };
  const f = computeFrame(plan, pose());
  const S = { x: 5, y: 6, z: 1.6 };
  const extent = { x: 10, y: 8, z: 3 };
  const facing = { x: Math.cos(-30 * D) * Math.cos(200 * D), y: Math.cos(-30 * D) * Math.sin(200 * D), z: Math.sin(-30 * D) };

  it('each first-order path: length via the reflection point, directivity at the real source', () => {
    plan.paths.forEach((p, i) => {
      if (p.order !== 1) return;
      const axis = p.walls[0][0];
      const at = p.walls[0][1] === '0' ? 0 : extent[axis];
      // Reflection point: where the source→wall→listener path meets the wall (equal-angle rule:
      // the ratio of the normal distances splits the tangential offset).
      const ds = Math.abs(S[axis] - at), dl = Math.abs(L[axis] - at);
      const t = ds / (ds + dl);
      const P = { x: S.x + t * (L.x - S.x), y: S.y + t * (L.y - S.y), z: S.z + t * (L.z - S.z) };
      P[axis] = at;
      const sp = Math.hypot(P.x - S.x, P.y - S.y, P.z - S.z);
      const pl = Math.hypot(L.x - P.x, L.y - P.y, L.z - P.z);
      expect(f.distance[i]).toBeCloseTo(sp + pl, 12);
      const cos = (facing.x * (P.x - S.x) + facing.y * (P.y - S.y) + facing.z * (P.z - S.z)) / sp;
      expect(f.dirGain[i]).toBeCloseTo(0.3 + 0.7 * cos, 12);
    });
  });

  it('an omni source on a wall and its image there arrive together with equal gain (+6 dB)', () => {
    const onWall = makeRenderPlan(scene([mono('obj1', { position: { x: 0, y: 5, z: 1 }, directivity: 1 })]), settings({ imageOrder: 1 }));
    const g = computeFrame(onWall, pose());
    const x0 = onWall.paths.findIndex((p) => p.walls[0] === 'x0');
    expect(g.distance[x0]).toBe(g.distance[0]);
    expect(g.gain[x0]).toBe(g.gain[0]);
  });
});

describe('computeFrame: edge cases stay finite', () => {
  it('listener exactly on the speaker: straight ahead, W only, the pattern\'s omni part', () => {
    const g = computeFrame(direct, pose({ x: 5, y: 6, z: 1.6, yaw: 30 * D, pitch: 10 * D }));
    expect(allFinite(g)).toBe(true);
    expect(g.distance[0]).toBe(0);
    expect(g.nearField[0]).toBe(0);
    expect(g.dirGain[0]).toBe(0.5);
    expect(g.distGain[0]).toBe(1);
    expect(g.azimuth[0]).toBeCloseTo(30 * D, 14);
    expect(g.elevation[0]).toBeCloseTo(-10 * D, 14); // nose down looks below the horizon
    expect(g.headAzimuth[0]).toBe(0);
    expect(g.headElevation[0]).toBe(0);
  });

  const full = makeRenderPlan(scene([src, array4('obj2')]), settings({ imageOrder: 2 }));

  it('NaN components fall back to the scene start pose (listenerStart, listenerYaw)', () => {
    const bad = computeFrame(full, { x: NaN, y: 3, z: 1.6, yaw: NaN, pitch: 0, roll: Infinity });
    const good = computeFrame(full, { x: 2, y: 3, z: 1.6, yaw: 90 * D, pitch: 0, roll: 0 });
    expect(allFinite(bad)).toBe(true);
    for (const k of FIELDS) expect(Array.from(bad[k])).toEqual(Array.from(good[k]));
  });

  it('a listener outside the room gets finite numbers and delays capped at maxDelay', () => {
    const g = computeFrame(full, pose({ x: -400, y: 900, z: -50 }));
    expect(allFinite(g)).toBe(true);
    for (let i = 0; i < g.delay.length; i++) {
      expect(g.delay[i]).toBeLessThanOrEqual(full.maxDelay);
      expect(g.delay[i]).toBeCloseTo(Math.min(g.distance[i] / 343, full.maxDelay), 14);
    }
  });

  it('a listener inside the room never reaches the delay cap', () => {
    for (const [x, y, z] of [[0, 0, 0], [10, 8, 3], [0, 8, 3], [10, 0, 0]]) {
      const g = computeFrame(full, pose({ x, y, z }));
      for (let i = 0; i < g.delay.length; i++) expect(g.delay[i]).toBeCloseTo(g.distance[i] / 343, 14);
    }
  });

  it('an empty scene gives empty arrays', () => {
    const g = computeFrame(makeRenderPlan(scene([]), settings()), pose());
    expect(g.gain).toHaveLength(0);
  });
});

describe('computeFrame: output reuse', () => {
  it('fills the given arrays in place and returns them', () => {
    const out = createFrameParams(direct.paths.length);
    const arrays = FIELDS.map((k) => out[k]);
    expect(computeFrame(direct, pose(), out)).toBe(out);
    const first = out.distance[0];
    computeFrame(direct, pose({ x: 3 }), out);
    expect(FIELDS.map((k) => out[k])).toEqual(arrays);
    expect(out.distance[0]).not.toBe(first);
    expect(out.distance[0]).toBeCloseTo(Math.hypot(2, 4), 14);
  });

  it('rejects an output of the wrong size and a non-plan', () => {
    expect(() => computeFrame(direct, pose(), createFrameParams(3))).toThrow(/out holds 3 paths, the plan has 1/);
    expect(() => computeFrame(/** @type {any} */ ({}), pose())).toThrow(/RenderPlan/);
    expect(() => createFrameParams(-1)).toThrow(/count/);
  });
});
