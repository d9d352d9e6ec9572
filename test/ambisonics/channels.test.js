import { describe, it, expect } from 'vitest';
import { channelCount, channelDegrees, maxOrder, minOrder } from '../../src/ambisonics/channels.js';

describe('channel sets', () => {
  it('counts (N+1)^2, 2N+1 and 2N+2 channels', () => {
    for (let n = 0; n <= 4; n++) expect(channelCount('3D', n)).toBe((n + 1) ** 2);
    for (let n = 0; n <= 15; n++) expect(channelCount('2D', n)).toBe(2 * n + 1);
    for (let n = 1; n <= 10; n++) expect(channelCount('mixed', n)).toBe(2 * n + 2);
  });

  it('has the limits of docs/conventions.md', () => {
    expect([maxOrder('3D'), maxOrder('2D'), maxOrder('mixed')]).toEqual([4, 15, 10]);
    expect([minOrder('3D'), minOrder('2D'), minOrder('mixed')]).toEqual([0, 0, 1]);
  });

  it('gives each channel its degree', () => {
    expect(Array.from(channelDegrees('3D', 2))).toEqual([0, 1, 1, 1, 2, 2, 2, 2, 2]);
    expect(Array.from(channelDegrees('2D', 3))).toEqual([0, 1, 1, 2, 2, 3, 3]);
    expect(Array.from(channelDegrees('mixed', 3))).toEqual([0, 1, 1, 1, 2, 2, 3, 3]);
    // A 3D degree n appears 2n+1 times.
    const d = channelDegrees('3D', 4);
    for (let n = 0; n <= 4; n++) expect(d.filter((x) => x === n).length).toBe(2 * n + 1);
  });

  it('rejects unknown types and out-of-range orders with clear messages', () => {
    expect(() => channelCount(/** @type {any} */ ('4D'), 1)).toThrow(/'3D', '2D' or 'mixed'/);
    expect(() => channelCount('3D', 5)).toThrow(/0 to 4/);
    expect(() => channelCount('2D', 16)).toThrow(/0 to 15/);
    expect(() => channelCount('mixed', 0)).toThrow(/1 to 10/);
    expect(() => channelCount('3D', 1.5)).toThrow(/integer/);
    expect(() => channelCount('3D', /** @type {any} */ ('2'))).toThrow(/integer/);
    expect(() => channelCount('3D', NaN)).toThrow(/integer/);
  });
});
