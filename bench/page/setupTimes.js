// One-off costs: reading each bundled SOFA file, designing decoders, resampling decoder filters.
import { readSofa } from '../../src/hrtf/sofa/readSofa.js';
import { designDecoder } from '../../src/hrtf/design.js';
import { resample } from '../../src/dsp/resample.js';
import { benchHrirs } from './decoders.js';

/**
 * @param {string[]} urls  /hrtf/*.sofa
 * @returns {Promise<{file:string, firstMs:number, warmMs:number, directions:number, taps:number, sampleRate:number}[]>}
 *   firstMs includes loading h5wasm for the first file; warmMs is a second read
 */
export async function sofaTimes(urls) {
  const out = [];
  for (const url of urls) {
    const res = await fetch(url);
    if (!res.ok) throw new Error(`cannot fetch ${url}: HTTP ${res.status}`);
    const bytes = new Uint8Array(await res.arrayBuffer());
    const file = url.split('/').pop();
    let t = performance.now();
    const set = await readSofa(bytes, { name: file });
    const firstMs = performance.now() - t;
    t = performance.now();
    await readSofa(bytes, { name: file });
    const warmMs = performance.now() - t;
    out.push({ file, firstMs, warmMs, directions: set.count, taps: set.length, sampleRate: set.sampleRate });
  }
  return out;
}

/**
 * @param {{type:'3D'|'2D'|'mixed', order:number}[]} layouts
 * @param {('vls'|'magls')[]} methods
 */
export async function designTimes(layouts, methods) {
  const hrirs = await benchHrirs();
  const out = [];
  for (const { type, order } of layouts) {
    for (const method of methods) {
      const t = performance.now();
      const d = designDecoder(hrirs, { type, order, method, maxRE: false });
      out.push({ type, order, method, ms: performance.now() - t, channels: d.channels, taps: d.length, hrtf: hrirs.meta?.source ?? '' });
    }
  }
  return out;
}

/**
 * Resamples every filter (both ears) of one decoder; FHK is measured at 48 kHz.
 * @param {{type:'3D'|'2D'|'mixed', order:number}} layout
 * @param {number} toRate
 */
export async function resampleTime(layout, toRate) {
  const hrirs = await benchHrirs();
  const d = designDecoder(hrirs, { ...layout, method: 'magls', maxRE: false });
  const t = performance.now();
  let taps = 0;
  for (const h of [...d.left, ...d.right]) taps += resample(h, d.sampleRate, toRate).length;
  return { ...layout, fromRate: d.sampleRate, toRate, filters: 2 * d.channels, tapsIn: d.length, tapsOut: taps / (2 * d.channels), ms: performance.now() - t };
}
