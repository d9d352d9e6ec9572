import { describe, it, expect } from 'vitest';
import { speakersFromScene } from '../../src/acoustics/speakers.js';
import { mono, array4, scene } from './sceneFixtures.js';

const D = Math.PI / 180;

describe('speakersFromScene: mono objects', () => {
  it('one speaker at the object, facing its orientation (azim 90°, elev −45° → (0, √½, −√½))', () => {
    const { speakers } = speakersFromScene(scene([mono('obj1', { orientation: { azim: 90, elev: -45 }, gain: 0.8 })]));
    expect(speakers).toHaveLength(1);
    const [s] = speakers;
    expect(s.id).toBe('obj1');
    expect(s.objectId).toBe('obj1');
    expect(s.channel).toBe(0);
    expect(s.gain).toBe(0.8);
    expect(s.position).toEqual({ x: 5, y: 6, z: 1.6 });
    expect(s.facing.x).toBeCloseTo(0, 15);
    expect(s.facing.y).toBeCloseTo(Math.SQRT1_2, 15);
    expect(s.facing.z).toBeCloseTo(-Math.SQRT1_2, 15);
  });

  it('copies directivity, distance law and the NFC request', () => {
    const [s] = speakersFromScene(scene([mono('obj1', { directivity: 0.3, distGain: { a: 2, g0: 0.5 }, nfc: true })])).speakers;
    expect(s.directivity).toBe(0.3);
    expect(s.distGain).toEqual({ a: 2, g0: 0.5 });
    expect(s.nfc).toBe(true);
  });
});

describe('speakersFromScene: four-channel arrays', () => {
  const arr = array4('obj2', { center: { x: 4, y: 4, z: 1.2 }, centerDistance: 0.5, rotation: 30, channelMapping: [2, 0, 3, 1], gain: 0.9 });
  const { speakers } = speakersFromScene(scene([arr]));

  it('four speakers on a horizontal circle, speaker k at azimuth rotation + 90°(k−1), facing outwards', () => {
    expect(speakers.map((s) => s.id)).toEqual(['obj2.s1', 'obj2.s2', 'obj2.s3', 'obj2.s4']);
    speakers.forEach((s, k) => {
      const az = (30 + 90 * k) * D;
      expect(s.position.x).toBeCloseTo(4 + 0.5 * Math.cos(az), 14);
      expect(s.position.y).toBeCloseTo(4 + 0.5 * Math.sin(az), 14);
      expect(s.position.z).toBeCloseTo(1.2, 14);
      expect(s.facing.x).toBeCloseTo(Math.cos(az), 14);
      expect(s.facing.y).toBeCloseTo(Math.sin(az), 14);
      expect(s.facing.z).toBeCloseTo(0, 14);
    });
  });

  it('each speaker reads the channel its mapping names', () => {
    expect(speakers.map((s) => s.channel)).toEqual([2, 0, 3, 1]);
  });

  it('an isolated array keeps its object gain', () => {
    for (const s of speakers) expect(s.gain).toBeCloseTo(0.9, 15);
  });

  it('two coincident arrays carry the power of one: gain × 1/√2 each', () => {
    const two = speakersFromScene(scene([arr, { ...arr, id: 'obj3' }])).speakers;
    expect(two).toHaveLength(8);
    for (const s of two) expect(s.gain).toBeCloseTo(0.9 / Math.SQRT2, 14);
  });

  it('mono objects are not normalised, however close to an array', () => {
    const sp = speakersFromScene(scene([arr, mono('obj9', { position: { x: 4, y: 4, z: 1.2 }, gain: 0.7 })])).speakers;
    expect(sp.find((s) => s.id === 'obj9').gain).toBe(0.7);
    expect(sp.find((s) => s.id === 'obj2.s1').gain).toBeCloseTo(0.9, 15);
  });
});

describe('speakersFromScene: buffers', () => {
  it('one buffer per distinct url; shared files are decoded once', () => {
    const url = 'https://x.test/shared.wav';
    const { buffers, speakers } = speakersFromScene(scene([mono('obj1', { url }), mono('obj2', { url }), mono('obj3')]));
    expect(buffers).toEqual([{ url, channels: 1 }, { url: 'https://x.test/obj3.wav', channels: 1 }]);
    expect(speakers.map((s) => s.bufferIndex)).toEqual([0, 0, 1]);
  });

  it('an array file has 4 channels; a url used by a mono and an array needs the larger count', () => {
    const url = 'https://x.test/both.wav';
    const { buffers, speakers } = speakersFromScene(scene([mono('obj1', { url }), array4('obj2', { url }), array4('obj3')]));
    expect(buffers).toEqual([{ url, channels: 4 }, { url: 'https://x.test/obj3.ogg', channels: 4 }]);
    expect(speakers.map((s) => s.bufferIndex)).toEqual([0, 0, 0, 0, 0, 1, 1, 1, 1]);
  });

  it('an empty scene has no speakers and no buffers', () => {
    expect(speakersFromScene(scene([]))).toEqual({ speakers: [], buffers: [] });
  });
});

describe('speakersFromScene: bad input', () => {
  it('names what is wrong', () => {
    expect(() => speakersFromScene(/** @type {any} */ ({}))).toThrow(/objects/);
    expect(() => speakersFromScene(scene([/** @type {any} */ ({ ...mono('obj1'), type: 'stereo' })]))).toThrow(/obj1.*unknown type stereo/);
    expect(() => speakersFromScene(scene([mono('obj1', { position: { x: 1, y: NaN, z: 0 } })]))).toThrow(/obj1.*position/);
    expect(() => speakersFromScene(scene([mono('obj1', { gain: -1 })]))).toThrow(/gain/);
    expect(() => speakersFromScene(scene([mono('obj1', { directivity: 2 })]))).toThrow(/directivity/);
    expect(() => speakersFromScene(scene([mono('obj1', { distGain: { a: 0, g0: 1 } })]))).toThrow(/distGain/);
    expect(() => speakersFromScene(scene([array4('obj1', { channelMapping: [1, 2, 3, 4] })]))).toThrow(/channelMapping/);
    expect(() => speakersFromScene(scene([array4('obj1', { centerDistance: 0 })]))).toThrow(/centerDistance/);
  });
});
