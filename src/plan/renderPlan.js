// Everything the engine needs to build the audio graph, computed once per scene and settings: the
// files, the virtual speakers, every propagation path and the exact node counts. Only what the scene
// needs is planned: no low-pass on direct paths, no image paths at image order 0, NFC only where
// the object asks for it, settings.nfc is on and the order has directional channels (N ≥ 1).

import { speakersFromScene } from '../acoustics/speakers.js';
import { imagePaths } from '../acoustics/imageSources.js';
import { reflectionLowpassHz } from '../acoustics/reflectionFilter.js';
import { validateSettings, channelCount, defaultEncoder } from './settings.js';
import { maxDelayFor } from './maxDelay.js';
import { nodeCounts } from './nodeCounts.js';
import { planNotes } from './planNotes.js';

/** @typedef {import('../acoustics/types.js').RenderPlan} RenderPlan */
/** @typedef {import('../acoustics/types.js').RenderSettings} RenderSettings */
/** @typedef {import('../acoustics/types.js').PathPlan} PathPlan */
/** @typedef {import('../scene/types.js').Scene} Scene */

/**
 * @param {Scene} scene normalised scene
 * @param {RenderSettings} settings
 * @returns {RenderPlan & {notes: string[]}} deeply frozen (frame.js caches per plan); `notes` states
 *   every limit the plan applied (src/plan/planNotes.js)
 */
export function makeRenderPlan(scene, settings) {
  const checked = validateSettings(settings);
  const s = { ...checked, encoder: checked.encoder ?? defaultEncoder() };
  if (!scene || !scene.room) throw new TypeError('makeRenderPlan: expected a normalised scene with a room');
  const { speakers, buffers } = speakersFromScene(scene);
  const channels = channelCount(s.type, s.order);

  /** @type {PathPlan[]} */
  const paths = [];
  speakers.forEach((sp, speakerIndex) => {
    const nfc = sp.nfc && s.nfc && s.order >= 1;
    for (const p of imagePaths(sp, scene.room, s.imageOrder)) {
      paths.push({
        id: p.order === 0 ? sp.id : `${sp.id}@${p.walls.join('-')}`,
        speakerIndex,
        order: p.order,
        walls: p.walls,
        position: p.position,
        facing: p.facing,
        lowpassHz: reflectionLowpassHz(p.order),
        nfc,
      });
    }
  });

  /** @type {RenderPlan & {notes: string[]}} */
  const plan = {
    settings: s,
    channels,
    room: structuredClone(scene.room),
    buffers,
    speakers,
    paths,
    maxDelay: maxDelayFor(scene.room, paths.map((p) => p.position)),
    counts: nodeCounts({ buffers, paths, type: s.type, order: s.order, channels, encoder: s.encoder }),
    notes: planNotes({ room: scene.room, settings: s, speakers, paths }),
  };
  return deepFreeze(plan);
}

/**
 * @template T
 * @param {T} o
 * @returns {T}
 */
function deepFreeze(o) {
  if (o && typeof o === 'object' && !Object.isFrozen(o)) {
    Object.freeze(o);
    for (const v of Object.values(o)) deepFreeze(v);
  }
  return o;
}
