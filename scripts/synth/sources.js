// The demo's source loops by name: how each is made, its seed and what it sounds like. The seed
// is per source, so adding or changing one source never changes the bytes of another.

import { createRng } from './prng.js';
import { DEMO_LOOP, normalizeLevel } from './loop.js';
import { guitarLoop } from './pluck.js';
import { organLoop } from './organ.js';
import { bassLoop } from './bass.js';
import { drumLoop } from './drums.js';
import { fluteLoop } from './flute.js';
import { noiseLoop } from './pink-noise.js';
import { voiceLoop } from './speech.js';

/**
 * @typedef {object} SourceDef
 * @property {number} seed
 * @property {string} description
 * @property {boolean} external  needs espeak-ng and sox at build time
 * @property {(spec: import('./loop.js').LoopSpec, rng: import('./prng.js').Rng) => Float64Array} make
 */

/** @type {Record<string, SourceDef>} */
export const SOURCES = {
  noise: { seed: 1, external: false, make: noiseLoop, description: 'pink-ish noise (Voss–McCartney), continuous' },
  guitar: { seed: 2, external: false, make: guitarLoop, description: 'Karplus–Strong plucked string, eighth-note arpeggios, F3–C5' },
  organ: { seed: 3, external: false, make: organLoop, description: 'additive organ pad with tremolo, chords held a bar, F2–E4' },
  bass: { seed: 4, external: false, make: (spec) => bassLoop(spec), description: 'band-limited saw bass, closing brightness, F1–C3' },
  drums: { seed: 5, external: false, make: drumLoop, description: 'kick / snare / hi-hat pattern, full spectrum, sharp transients' },
  flute: { seed: 6, external: false, make: fluteLoop, description: 'flute-like lead with delayed vibrato and breath, C5–C6' },
  voice: { seed: 7, external: true, make: (spec) => voiceLoop(spec), description: 'espeak-ng speech, one phrase per bar' },
};

// -20 dBFS RMS, peaks at most -3 dBFS: headroom for the Vorbis encoder's overshoot.
export const LOOP_RMS = 0.1;
export const LOOP_MAX_PEAK = 0.708;

/**
 * One source loop at the demo tempo and level.
 * @param {string} name  a key of SOURCES
 * @param {import('./loop.js').LoopSpec} [spec]
 * @returns {Float64Array}
 */
export function renderSource(name, spec = DEMO_LOOP) {
  const def = SOURCES[name];
  if (!def) throw new Error(`renderSource: unknown source "${name}" (known: ${Object.keys(SOURCES).join(', ')})`);
  return normalizeLevel(def.make(spec, createRng(def.seed)), LOOP_RMS, LOOP_MAX_PEAK);
}
