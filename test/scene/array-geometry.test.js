import { describe, it, expect } from 'vitest';
import { arraySpeakerLayout } from '../../src/scene/array-geometry.js';

describe('arraySpeakerLayout', () => {
  const center = { x: 2, y: 3, z: 1.2 };

  it('rotation 0: speaker1..4 at +x, +y, -x, -y of the centre, facing outwards', () => {
    const s = arraySpeakerLayout(center, 0.5, 0);
    expect(s.map((k) => k.position)).toEqual([
      { x: 2.5, y: 3, z: 1.2 }, { x: 2, y: 3.5, z: 1.2 }, { x: 1.5, y: 3, z: 1.2 }, { x: 2, y: 2.5, z: 1.2 },
    ]);
    expect(s.map((k) => k.facing)).toEqual([
      { x: 1, y: 0, z: 0 }, { x: 0, y: 1, z: 0 }, { x: -1, y: 0, z: 0 }, { x: 0, y: -1, z: 0 },
    ]);
  });

  it('any rotation: each speaker is centerDistance from the centre at azimuth rotation + 90(k-1), facing away', () => {
    for (const rotation of [30, -135, 400, 12.5]) {
      const s = arraySpeakerLayout(center, 0.7, rotation);
      s.forEach((speaker, k) => {
        const dx = speaker.position.x - center.x;
        const dy = speaker.position.y - center.y;
        expect(Math.hypot(dx, dy)).toBeCloseTo(0.7, 12);
        const expected = ((rotation + 90 * k) * Math.PI) / 180;
        expect(Math.cos(Math.atan2(dy, dx) - expected)).toBeCloseTo(1, 12);
        expect(speaker.facing.x * dx + speaker.facing.y * dy).toBeCloseTo(0.7, 12);
        expect(speaker.position.z).toBe(center.z);
      });
    }
  });
});
