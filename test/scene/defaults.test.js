import { describe, it, expect } from 'vitest';
import { SCENE_DEFAULTS } from '../../src/scene/defaults.js';
import { validateScene } from '../../src/scene/validate.js';

describe('SCENE_DEFAULTS', () => {
  it('holds the values the format promises (conventions, paper §V-B and Fig. 3)', () => {
    expect(SCENE_DEFAULTS.earHeight).toBe(1.6);
    expect(SCENE_DEFAULTS.room.listenerYaw).toBe(90);
    expect(SCENE_DEFAULTS.mono).toEqual({
      gain: 1, nfc: false, orientation: { azim: 0, elev: 0 }, directivity: 1, distGain: { a: 1.4, g0: 1 },
    });
    expect(SCENE_DEFAULTS.fourChannelArray).toEqual({
      gain: 1, nfc: false, rotation: 0, directivity: 0.5, distGain: { a: 1.4, g0: 0 }, centerDistance: 0.5,
      channelMapping: [0, 1, 2, 3],
    });
  });

  it('is frozen all the way down', () => {
    expect(Object.isFrozen(SCENE_DEFAULTS)).toBe(true);
    expect(Object.isFrozen(SCENE_DEFAULTS.mono.distGain)).toBe(true);
    expect(Object.isFrozen(SCENE_DEFAULTS.fourChannelArray.channelMapping)).toBe(true);
  });

  it('a minimal scene gets every default, as fresh copies the caller may edit', () => {
    const minimal = [
      { type: 'room', width: 5, length: 5, height: 3, listenerStart: { x: 1, y: 1 } },
      { type: 'mono', position: { x: 2, y: 2 }, file: 'a.wav' },
      { type: 'fourChannelArray', center: { x: 3, y: 3 }, file: 'b.wav' },
    ];
    const r = validateScene(minimal);
    expect(r.problems).toEqual([]);
    const [mono, array] = r.scene.objects;
    expect(mono).toEqual({
      type: 'mono', id: 'obj1', name: 'mono 1', position: { x: 2, y: 2, z: 1.6 }, gain: 1, nfc: false,
      orientation: { azim: 0, elev: 0 }, directivity: 1, distGain: { a: 1.4, g0: 1 }, file: 'a.wav', url: 'a.wav',
    });
    expect(array).toEqual({
      type: 'fourChannelArray', id: 'obj2', name: 'fourChannelArray 2', center: { x: 3, y: 3, z: 1.6 },
      centerDistance: 0.5, rotation: 0, directivity: 0.5, gain: 1, nfc: false, distGain: { a: 1.4, g0: 0 },
      file: 'b.wav', url: 'b.wav', channelMapping: [0, 1, 2, 3],
    });
    expect(r.scene.room.listenerStart.z).toBe(1.6);
    expect(r.scene.room.listenerYaw).toBe(90);
    array.channelMapping[0] = 3;
    mono.distGain.a = 9;
    expect(SCENE_DEFAULTS.fourChannelArray.channelMapping[0]).toBe(0);
    expect(SCENE_DEFAULTS.mono.distGain.a).toBe(1.4);
  });
});
