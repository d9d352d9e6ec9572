import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseScene } from '../../src/scene/parse.js';

const dir = new URL('../fixtures/scenes/', import.meta.url);
const read = (/** @type {string} */ name) => readFileSync(new URL(name, dir), 'utf8');

/** line and column (1-based) of an occurrence of `needle`, counted from the raw text */
function find(text, needle, occurrence = 0) {
  let at = -1;
  for (let k = 0; k <= occurrence; k++) at = text.indexOf(needle, at + 1);
  const lines = text.slice(0, at).split('\n');
  return { line: lines.length, column: lines[lines.length - 1].length + 1 };
}

describe('the paper\'s Fig. 2 as printed', () => {
  const text = read('paper-fig2-as-printed.json');

  it('is rejected by JSON.parse too (so the fixture really is the broken figure)', () => {
    expect(() => JSON.parse(text)).toThrow();
  });

  it('fails, naming the duplicate "center" and the wrapped key with line and column', () => {
    const r = parseScene(text);
    expect(r.ok).toBe(false);
    expect(r.scene).toBeNull();
    const errors = r.problems.filter((p) => p.severity === 'error');
    expect(errors).toHaveLength(2);

    const duplicate = errors.find((p) => p.message.includes('duplicate key "center"'));
    expect(duplicate).toMatchObject({ path: '[2].center', ...find(text, '"center"', 1) });
    expect(duplicate.message).toContain(`line ${find(text, '"center"').line}`);

    const wrapped = errors.find((p) => p.message.includes('line break inside a string'));
    // The break is the character right after the quote that opens "speaker3".
    const quote = find(text, '"\n    speaker3');
    expect(wrapped).toMatchObject({ line: quote.line, column: quote.column + 1, path: '[2].channelMapping' });
  });
});

describe('the paper\'s Fig. 2 with minimal fixes', () => {
  const text = read('paper-fig2-corrected.json');
  const r = parseScene(text, { baseUrl: 'https://example.org/scenes/fig2.json' });

  it('passes without problems', () => {
    expect(r.problems).toEqual([]);
    expect(r.ok).toBe(true);
  });

  it('keeps the values printed in the paper and fills every default', () => {
    expect(r.scene.room).toEqual({
      width: 4.5, length: 5.5, height: 4, listenerStart: { x: 2, y: 1, z: 1.6 }, listenerYaw: 90,
    });
    expect(r.scene.objects).toEqual([
      {
        type: 'mono', id: 'obj1', name: 'Noise', position: { x: 1, y: 1, z: 1 }, gain: 0.8, nfc: true,
        orientation: { azim: 90, elev: -45 }, directivity: 1, distGain: { a: 1.4, g0: 1 },
        file: 'sounds/noise.wav', url: 'https://example.org/scenes/sounds/noise.wav',
      },
      {
        type: 'fourChannelArray', id: 'obj2', name: 'Oktava', center: { x: 4, y: 4, z: 1.6 }, centerDistance: 0.5,
        rotation: 0, directivity: 0.5, gain: 1, nfc: false, distGain: { a: 1.4, g0: 0 },
        file: 'sounds/oktava1.ogg', url: 'https://example.org/scenes/sounds/oktava1.ogg',
        channelMapping: [0, 1, 2, 3],
      },
    ]);
  });

  it('differs from the printed figure only by the duplicate line and the wrapped key', () => {
    const printed = read('paper-fig2-as-printed.json');
    const fixed = printed.replace('    "center": {"x":4,"y":4},\n', '').replace('"\n    speaker3"', '\n    "speaker3"');
    expect(fixed).toBe(text);
  });
});
