import { describe, it, expect } from 'vitest';
import { rotatorGainCount, nodeCounts } from '../../src/plan/nodeCounts.js';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { mono, array4, scene, settings } from '../acoustics/sceneFixtures.js';

describe('rotatorGainCount', () => {
  it('3D: Σ (2n+1)² over n = 1..N', () => {
    expect(rotatorGainCount('3D', 0)).toBe(0);
    expect(rotatorGainCount('3D', 1)).toBe(9);
    expect(rotatorGainCount('3D', 4)).toBe(9 + 25 + 49 + 81);
  });
  it('2D and mixed: one 2×2 yaw block per horizontal pair', () => {
    expect(rotatorGainCount('2D', 0)).toBe(0);
    expect(rotatorGainCount('2D', 15)).toBe(60);
    expect(rotatorGainCount('mixed', 3)).toBe(12);
  });
});

describe('node counts of hand-built scenes', () => {
  // Two monos sharing one file (the first asks for NFC) and one array with its own 4-channel file.
  const objects = [
    mono('obj1', { url: 'https://x.test/a.wav', nfc: true }),
    mono('obj2', { url: 'https://x.test/a.wav', position: { x: 8, y: 1, z: 1 } }),
    array4('obj3'),
  ];

  it('3D order 3, first-order images, NFC on', () => {
    const plan = makeRenderPlan(scene(objects), settings({ type: '3D', order: 3, imageOrder: 1, nfc: true }));
    // 6 speakers × 7 paths = 42; 16 channels.
    const expected = {
      bufferSources: 2, splitters: 1, delays: 42, pathGains: 42, lowpasses: 36, nfc: 7,
      encoderGains: 42 * 16, encoderBuses: 16, rotatorGains: 9 + 25 + 49, rotatorBuses: 16, convolvers: 16, output: 2,
    };
    const total = 2 + 1 + 42 + 42 + 36 + 7 + 672 + 16 + 83 + 16 + 16 + 2;
    expect(plan.counts).toEqual({ ...expected, total });
  });

  it('2D order 5, no images, NFC off', () => {
    const plan = makeRenderPlan(scene(objects), settings({ type: '2D', order: 5, imageOrder: 0, nfc: false }));
    // 6 paths, 11 channels, 5 yaw blocks.
    expect(plan.counts).toEqual({
      bufferSources: 2, splitters: 1, delays: 6, pathGains: 6, lowpasses: 0, nfc: 0,
      encoderGains: 66, encoderBuses: 11, rotatorGains: 20, rotatorBuses: 11, convolvers: 11, output: 2,
      total: 2 + 1 + 6 + 6 + 0 + 0 + 66 + 11 + 20 + 11 + 11 + 2,
    });
  });

  it('mixed order 2, second-order images: 25 paths per speaker, NFC only on the object asking', () => {
    const plan = makeRenderPlan(scene(objects), settings({ type: 'mixed', order: 2, imageOrder: 2, nfc: true }));
    // 6 × 25 = 150 paths, 144 reflected, 25 with NFC; 6 channels, 2 yaw blocks.
    expect(plan.counts).toEqual({
      bufferSources: 2, splitters: 1, delays: 150, pathGains: 150, lowpasses: 144, nfc: 25,
      encoderGains: 900, encoderBuses: 6, rotatorGains: 8, rotatorBuses: 6, convolvers: 6, output: 2,
      total: 2 + 1 + 150 + 150 + 144 + 25 + 900 + 6 + 8 + 6 + 6 + 2,
    });
  });

  it('order 0 has no directional channels, so no NFC nodes', () => {
    const plan = makeRenderPlan(scene(objects), settings({ type: '3D', order: 0, imageOrder: 0, nfc: true }));
    expect(plan.counts.nfc).toBe(0);
    expect(plan.counts.encoderGains).toBe(6);
    expect(plan.counts.rotatorGains).toBe(0);
  });

  it('nodeCounts works on bare descriptions too (for the engine)', () => {
    const c = nodeCounts({ buffers: [{ channels: 2 }, { channels: 1 }], paths: [{ order: 0, nfc: true }, { order: 2, nfc: false }], type: '3D', order: 1, channels: 4 });
    expect(c).toEqual({
      bufferSources: 2, splitters: 1, delays: 2, pathGains: 2, lowpasses: 1, nfc: 1,
      encoderGains: 8, encoderBuses: 4, rotatorGains: 9, rotatorBuses: 4, convolvers: 4, output: 2, total: 40,
    });
  });
});
