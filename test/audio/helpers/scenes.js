// Scenes for the engine tests, written as scene-file JSON and run through the real parser and
// planner, so the tests exercise the same path as the app.
import { parseScene } from '../../../src/scene/parse.js';
import { makeRenderPlan } from '../../../src/plan/renderPlan.js';

/**
 * @param {object[]} objects   scene-file objects (mono / fourChannelArray)
 * @param {object} [room]      overrides of the room object
 */
export function sceneOf(objects, room = {}) {
  const text = JSON.stringify([
    { type: 'room', width: 10, length: 10, height: 4, listenerStart: { x: 5, y: 5, z: 1.6 }, ...room },
    ...objects,
  ]);
  const parsed = parseScene(text, { baseUrl: 'file:///scenes/test.json' });
  if (!parsed.ok) throw new Error(`test scene invalid: ${parsed.problems.map((p) => `${p.path}: ${p.message}`).join('; ')}`);
  return parsed.scene;
}

/**
 * A mono object; defaults: omni (directivity 1), gain 1, distGain a = 1.4, g0 = 1, no NFC.
 * @param {object} fields
 */
export function mono(fields) {
  return {
    type: 'mono', name: fields.name ?? 'src', position: fields.position, gain: fields.gain ?? 1,
    NFC: fields.NFC ?? 0, orientation: fields.orientation ?? { azim: 0, elev: 0 },
    directivity: fields.directivity ?? 1, distGain: fields.distGain ?? { a: 1.4, g0: 1 },
    file: fields.file ?? 'click.wav',
  };
}

/**
 * @param {object} scene
 * @param {Partial<import('../../../src/acoustics/types.js').RenderSettings>} [settings]
 */
export function planOf(scene, settings = {}) {
  return makeRenderPlan(scene, { type: '3D', order: 1, imageOrder: 0, nfc: false, ...settings });
}

/** Two monos (one with NFC, another file) and a four-channel array: every kind of node at once. */
export function graphTestScene() {
  return sceneOf([
    mono({ name: 'a', position: { x: 2, y: 7, z: 1.2 }, NFC: 1 }),
    mono({ name: 'b', position: { x: 8, y: 2, z: 2 }, file: 'other.wav' }),
    {
      type: 'fourChannelArray', name: 'arr', center: { x: 7, y: 6 }, centerDistance: 0.5, directivity: 0.5,
      gain: 1, file: 'four.wav', channelMapping: { speaker1: 1, speaker2: 2, speaker3: 3, speaker4: 4 },
    },
  ]);
}
