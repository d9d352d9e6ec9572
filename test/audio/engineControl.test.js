import { describe, it, expect } from 'vitest';
import { sceneOf, mono, planOf } from './helpers/scenes.js';
import { fakeEngine } from './helpers/engineKit.js';
import { poseTrack } from '../../src/audio/poseTrack.js';
import { startAnimationLoop } from '../../src/audio/animationLoop.js';

const scene = sceneOf([mono({ position: { x: 2, y: 7, z: 1.2 } })]);
const DEG = Math.PI / 180;

describe('pose track', () => {
  it('interpolates linearly and turns yaw the short way round', () => {
    const track = poseTrack([{ t: 0, x: 0, y: 0, z: 1, yaw: 350 }, { t: 2, x: 4, y: -2, z: 2, yaw: 10, pitch: 20, roll: -10 }]);
    expect(track.duration).toBe(2);
    const mid = track.at(1);
    expect(mid.x).toBeCloseTo(2, 12);
    expect(mid.y).toBeCloseTo(-1, 12);
    expect(mid.z).toBeCloseTo(1.5, 12);
    // 350 -> 10 is +20 deg, so halfway is 360 (= 0), not 180.
    expect(Math.cos(mid.yaw)).toBeCloseTo(1, 12);
    expect(Math.sin(mid.yaw)).toBeCloseTo(0, 12);
    expect(mid.pitch).toBeCloseTo(10 * DEG, 12);
    expect(mid.roll).toBeCloseTo(-5 * DEG, 12);
    // Held before the start and after the end.
    expect(track.at(-1).x).toBe(0);
    expect(track.at(9).x).toBe(4);
  });

  it('fills z and yaw from defaults and rejects bad points clearly', () => {
    const track = poseTrack([{ t: 0, x: 1, y: 2 }], { z: 1.7, yaw: 45 });
    expect(track.at(0)).toEqual({ x: 1, y: 2, z: 1.7, yaw: 45 * DEG, pitch: 0, roll: 0 });
    expect(() => poseTrack([])).toThrow(/non-empty array/);
    expect(() => poseTrack([{ t: 0, x: 0, y: NaN }])).toThrow(/point 0: y must be a finite number/);
    expect(() => poseTrack([{ t: 1, x: 0, y: 0 }, { t: 1, x: 1, y: 0 }])).toThrow(/point 1: t = 1 s must be later/);
  });
});

describe('engine control', () => {
  it('ramps the master volume and fades it for pause and resume, never jumping', async () => {
    const { ctx, engine } = fakeEngine(planOf(scene));
    const master = ctx.nodes.find((n) => n.kind === 'gain' && n.connections.some((c) => c.dest === ctx.destination));
    engine.start(0);
    ctx.currentTime = 1;
    engine.setVolume(0.5);
    expect(master.gain.events.slice(-1)[0]).toEqual({ type: 'linear', value: 0.5, time: 1.02 });
    ctx.currentTime = 2;
    await engine.pause();
    expect(master.gain.events.slice(-1)[0]).toEqual({ type: 'linear', value: 0, time: 2.05 });
    engine.setVolume(0.8); // while paused: remembered, not heard
    expect(master.gain.last).toBe(0);
    ctx.currentTime = 3;
    await engine.resume();
    expect(master.gain.events.slice(-1)[0]).toEqual({ type: 'linear', value: 0.8, time: 3.05 });
    expect(ctx.valueWrites.length).toBe(0);
  });

  it('animation loop ticks while the listener moves and goes idle when nothing changes', () => {
    const { ctx, engine } = fakeEngine(planOf(scene));
    const queue = [];
    const loop = startAnimationLoop(engine, { requestFrame: (cb) => queue.push(cb), cancelFrame: () => {} });
    const runFrame = () => { ctx.currentTime += 1 / 60; queue.shift()(); };
    runFrame(); // the first frame after start
    expect(queue.length).toBe(0);
    expect(loop.running()).toBe(false);
    engine.setPose({ x: 3, y: 3, z: 1.6, yaw: 1, pitch: 0, roll: 0 });
    expect(queue.length).toBe(1);
    engine.setPose({ x: 3.1, y: 3, z: 1.6, yaw: 1, pitch: 0, roll: 0 }); // same frame: no second request
    expect(queue.length).toBe(1);
    runFrame();
    expect(queue.length).toBe(0);
    // A crossfade keeps it running until the old part is disposed.
    engine.setPlan(planOf(scene, { imageOrder: 1 }));
    for (let k = 0; k < 60 && queue.length; k++) runFrame();
    expect(queue.length).toBe(0);
    expect(engine.nodeCounts().delays).toBe(7);
    loop.stop();
    engine.setPose({ x: 4, y: 3, z: 1.6, yaw: 1, pitch: 0, roll: 0 });
    expect(queue.length).toBe(0);
  });

  it('holds the last finite value of each pose component', () => {
    const { engine } = fakeEngine(planOf(scene));
    engine.setPose({ x: 3, y: 4, z: 1.5, yaw: 0.5, pitch: 0.1, roll: 0 });
    expect(engine.setPose({ x: NaN, y: 6, z: Infinity, yaw: NaN, pitch: 0.1, roll: 0 })).toBe(true);
    expect(engine.pose).toEqual({ x: 3, y: 6, z: 1.5, yaw: 0.5, pitch: 0.1, roll: 0 });
    expect(engine.setPose({ x: NaN })).toBe(false);
  });
});

describe('renderWalk input checks', () => {
  it('names the bad option', async () => {
    const { renderWalk } = await import('../../src/audio/renderWalk.js');
    const { OfflineAudioContext } = await import('node-web-audio-api');
    const plan = planOf(scene);
    const base = { OfflineAudioContext, sampleRate: 48000, plan, decoder: null, loadBuffers: async () => [], poses: [{ t: 0, x: 1, y: 1 }], duration: 1 };
    await expect(renderWalk(/** @type {any} */ ({ ...base, OfflineAudioContext: undefined }))).rejects.toThrow(/OfflineAudioContext/);
    await expect(renderWalk({ ...base, sampleRate: 100 })).rejects.toThrow(/sampleRate must be an integer/);
    await expect(renderWalk({ ...base, duration: undefined })).rejects.toThrow(/duration must be positive/);
    await expect(renderWalk({ ...base, tickRate: 0 })).rejects.toThrow(/tickRate/);
    await expect(renderWalk({ ...base, loadBuffers: async () => [] })).rejects.toThrow(/1 audio file/);
  });
});
