// A mono object: one audio track (a spot microphone, say) played from one virtual speaker.

import { SCENE_DEFAULTS } from './defaults.js';
import { memberPath } from './json-path.js';
import { readNumber, readObject, warnUnknownFields } from './fields.js';
import { readDirectivity, readDistGain, readFile, readGain, readName, readNfc } from './object-fields.js';
import { readPoint } from './point.js';

export const MONO_FIELDS = Object.freeze([
  'type', 'name', 'position', 'gain', 'NFC', 'orientation', 'directivity', 'distGain', 'file',
]);

const ORIENTATION_FIELDS = Object.freeze(['azim', 'elev']);

/**
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {number} index   position in the file, which fixes the id
 * @param {string|undefined} baseUrl
 * @returns {import('./types.js').MonoObject|undefined}
 */
export function readMono(report, obj, path, index, baseUrl) {
  const d = SCENE_DEFAULTS.mono;
  const before = report.errorCount();
  const name = readName(report, obj, path, { type: 'mono', index });
  const position = readPoint(report, obj, 'position', path, ' — mono objects use "position", arrays "center"');
  const gain = readGain(report, obj, path, d.gain);
  const nfc = readNfc(report, obj, path, d.nfc);
  const orientation = readOrientation(report, obj, path);
  const directivity = readDirectivity(report, obj, path, d.directivity);
  const distGain = readDistGain(report, obj, path, d.distGain);
  const source = readFile(report, obj, path, baseUrl);
  warnUnknownFields(report, obj, path, MONO_FIELDS, 'a mono object', { nfc: 'NFC', center: 'position' });
  if (report.errorCount() > before) return undefined;
  return {
    type: 'mono', id: `obj${index}`, name, position, gain, nfc, orientation, directivity, distGain,
    file: source.file, url: source.url,
  };
}

/**
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @returns {{azim:number, elev:number}|undefined}
 */
function readOrientation(report, obj, path) {
  const fallback = SCENE_DEFAULTS.mono.orientation;
  const found = readObject(report, obj, 'orientation', path, { shape: '{"azim": …, "elev": …} (degrees)' });
  if (found === null) return { azim: fallback.azim, elev: fallback.elev };
  if (found === undefined) return undefined;
  const at = memberPath(path, 'orientation');
  const azim = readNumber(report, found, 'azim', at, { fallback: fallback.azim });
  const elev = readNumber(report, found, 'elev', at, { fallback: fallback.elev });
  warnUnknownFields(report, found, at, ORIENTATION_FIELDS, 'an orientation', { azimuth: 'azim', elevation: 'elev' });
  if (elev !== undefined && Math.abs(elev) > 90) {
    report.warning(memberPath(at, 'elev'), `elevation ${elev}° is beyond ±90°: the speaker then faces backwards (azimuth + 180°)`);
  }
  if (azim === undefined || elev === undefined) return undefined;
  return { azim, elev };
}
