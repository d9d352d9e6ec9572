// The benchmark's scene: K mono objects spread over a mid-sized room, built as scene-file text and
// run through the real parser, so the plan sees exactly what a user's file would give it.
import { parseScene } from '../../src/scene/parse.js';

export const ROOM = Object.freeze({ width: 12, length: 16, height: 4 });
export const LISTENER = Object.freeze({ x: 6, y: 4, z: 1.6 });

const GOLDEN = Math.PI * (3 - Math.sqrt(5));

/**
 * Positions on a golden-angle spiral around the room centre: deterministic, no two objects on top
 * of each other, every distance from 0.7 m to ~7 m represented, heights 0.8–3.2 m.
 * @param {number} k
 * @param {number} count
 */
function position(k, count) {
  const r = 0.5 + 5 * Math.sqrt((k + 0.5) / count);
  const phi = k * GOLDEN;
  const z = 0.8 + 2.4 * (((k * 7) % 11) / 10);
  return {
    x: round(ROOM.width / 2 + r * Math.cos(phi) * 0.9),
    y: round(ROOM.length / 2 + r * Math.sin(phi) * 1.2),
    z: round(z),
  };
}

const round = (v) => Math.round(v * 100) / 100;

/**
 * @param {number} count  K objects, 1..1024
 * @param {{nfc?: boolean}} [options]  NFC asked for on every object (default off)
 * @returns {import('../../src/scene/types.js').Scene}
 */
export function syntheticScene(count, { nfc = false } = {}) {
  if (!Number.isInteger(count) || count < 1 || count > 1024) {
    throw new RangeError(`syntheticScene: object count must be an integer 1..1024, got ${count}`);
  }
  /** @type {object[]} */
  const file = [{ type: 'room', ...ROOM, listenerStart: { x: LISTENER.x, y: LISTENER.y, z: LISTENER.z } }];
  for (let k = 0; k < count; k++) {
    file.push({
      type: 'mono',
      name: `noise ${k + 1}`,
      position: position(k, count),
      gain: 0.5,
      NFC: nfc ? 1 : 0,
      orientation: { azim: (k * 37) % 360 - 180, elev: 0 },
      directivity: 0.5,
      distGain: { a: 1.4, g0: 1 },
      // One file per object: K buffer sources, as K spot microphones would be.
      file: `noise-${k + 1}.wav`,
    });
  }
  const result = parseScene(JSON.stringify(file), { baseUrl: 'http://bench.invalid/' });
  if (!result.ok) throw new Error(`syntheticScene: the generated scene is invalid: ${result.problems.map((p) => `${p.path} ${p.message}`).join('; ')}`);
  return result.scene;
}
