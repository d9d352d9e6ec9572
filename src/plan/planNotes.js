// What the plan decided that a user checking numbers would otherwise not see: limits it applied
// and physics that looks like a bug (a coincident image is +6 dB on purpose). One sentence each,
// printed by the render CLI and shown by the UI; an empty list means nothing was changed.

import { SPEED_OF_SOUND } from '../acoustics/propagation.js';
import { longestPath, WEB_AUDIO_MAX_DELAY, DELAY_MARGIN_FACTOR, DELAY_MARGIN_SECONDS } from './maxDelay.js';

/** @typedef {import('../acoustics/types.js').PathPlan} PathPlan */
/** @typedef {import('../acoustics/types.js').VirtualSpeaker} VirtualSpeaker */

/** m: an image closer than this to its source is the same point (rounding of 2·0 − x). */
const SAME_POINT = 1e-9;
/** Speakers named in one note before "and N more". */
const LISTED = 5;

/**
 * @param {object} o
 * @param {import('../scene/types.js').Room} o.room
 * @param {Readonly<import('../acoustics/types.js').RenderSettings>} o.settings
 * @param {VirtualSpeaker[]} o.speakers
 * @param {PathPlan[]} o.paths
 * @returns {string[]}
 */
export function planNotes({ room, settings, speakers, paths }) {
  const notes = [];
  const longest = longestPath(room, paths.map((p) => p.position));
  const needed = (longest / SPEED_OF_SOUND) * DELAY_MARGIN_FACTOR + DELAY_MARGIN_SECONDS;
  if (needed > WEB_AUDIO_MAX_DELAY) {
    notes.push(`delay lines capped at ${WEB_AUDIO_MAX_DELAY} s (Web Audio's limit is 180 s): the longest path, `
      + `${fmt(longest)} m, needs ${fmt(needed)} s; paths longer than ${fmt((WEB_AUDIO_MAX_DELAY - DELAY_MARGIN_SECONDS) / DELAY_MARGIN_FACTOR * SPEED_OF_SOUND)} m arrive early`);
  }
  if (settings.order === 0 && speakers.some((s) => s.nfc) && settings.nfc) {
    notes.push('NFC is off at order 0: W has no near-field term to compensate');
  }
  const onWall = [];
  for (const p of paths) {
    if (p.order !== 1) continue;
    const s = speakers[p.speakerIndex];
    const d = Math.hypot(p.position.x - s.position.x, p.position.y - s.position.y, p.position.z - s.position.z);
    if (d < SAME_POINT) onWall.push(`${s.name} (${s.id}) on wall ${p.walls[0]}`);
  }
  if (onWall.length) {
    const shown = onWall.slice(0, LISTED).join(', ') + (onWall.length > LISTED ? ` and ${onWall.length - LISTED} more` : '');
    notes.push(`${shown}: a speaker on a wall coincides with its image there, two equal paths, +6 dB `
      + '(a rigid wall doubles the pressure)');
  }
  return notes;
}

/** @param {number} v */
function fmt(v) {
  return Number(v.toPrecision(4)).toString();
}
