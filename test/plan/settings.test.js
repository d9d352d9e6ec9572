import { describe, it, expect } from 'vitest';
import { validateSettings, channelCount } from '../../src/plan/settings.js';

const ok = { type: '3D', order: 2, imageOrder: 1, nfc: false };

describe('validateSettings', () => {
  it.each([['3D', 0], ['3D', 4], ['2D', 0], ['2D', 15], ['mixed', 1], ['mixed', 10]])('accepts %s order %d', (type, order) => {
    expect(validateSettings({ ...ok, type, order })).toEqual({ ...ok, type, order });
  });

  it.each([['3D', 5], ['3D', -1], ['2D', 16], ['mixed', 0], ['mixed', 11], ['3D', 2.5], ['3D', NaN], ['2D', '3']])(
    'rejects %s order %s naming the allowed range', (type, order) => {
      expect(() => validateSettings({ ...ok, type, order: /** @type {any} */ (order) })).toThrow(/settings.order: .* needs an integer order \d+\.\.\d+/);
    });

  it('rejects unknown types, image orders and a non-boolean nfc', () => {
    expect(() => validateSettings({ ...ok, type: /** @type {any} */ ('5.1') })).toThrow(/settings.type must be '3D', '2D' or 'mixed', got "5.1"/);
    expect(() => validateSettings({ ...ok, type: /** @type {any} */ ('toString') })).toThrow(/settings.type/);
    expect(() => validateSettings({ ...ok, imageOrder: /** @type {any} */ (3) })).toThrow(/settings.imageOrder must be 0, 1 or 2, got 3/);
    expect(() => validateSettings({ ...ok, nfc: /** @type {any} */ (1) })).toThrow(/settings.nfc must be true or false/);
    expect(() => validateSettings(/** @type {any} */ (null))).toThrow(/settings must be an object/);
  });

  it('returns a frozen copy', () => {
    const s = validateSettings(ok);
    expect(s).not.toBe(ok);
    expect(Object.isFrozen(s)).toBe(true);
  });
});

describe('channelCount', () => {
  it('3D (N+1)², 2D 2N+1, mixed 2N+2', () => {
    expect([0, 1, 2, 3, 4].map((n) => channelCount('3D', n))).toEqual([1, 4, 9, 16, 25]);
    expect([0, 1, 7, 15].map((n) => channelCount('2D', n))).toEqual([1, 3, 15, 31]);
    expect([1, 2, 10].map((n) => channelCount('mixed', n))).toEqual([4, 6, 22]);
  });
  it('every allowed setting fits Web Audio\'s 32-channel limit', () => {
    expect(channelCount('3D', 4)).toBeLessThanOrEqual(32);
    expect(channelCount('2D', 15)).toBeLessThanOrEqual(32);
    expect(channelCount('mixed', 10)).toBeLessThanOrEqual(32);
  });
  it('rejects an unknown type', () => {
    expect(() => channelCount(/** @type {any} */ ('4D'), 1)).toThrow(/type must be/);
  });
});
