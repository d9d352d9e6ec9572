// A fourChannelArray: a four-capsule microphone array, played back as four virtual speakers on a
// horizontal circle around its centre (layout in array-geometry.js).

import { SCENE_DEFAULTS } from './defaults.js';
import { SCENE_LIMITS } from './limits.js';
import { describeValue } from './describe-value.js';
import { memberPath } from './json-path.js';
import { hasField, readNumber, readObject, warnUnknownFields } from './fields.js';
import { readDirectivity, readDistGain, readFile, readGain, readName, readNfc } from './object-fields.js';
import { readPoint } from './point.js';

export const ARRAY_FIELDS = Object.freeze([
  'type', 'name', 'center', 'centerDistance', 'orientation', 'directivity', 'gain', 'NFC', 'distGain', 'file',
  'channelMapping',
]);

const SPEAKER_KEYS = Object.freeze(['speaker1', 'speaker2', 'speaker3', 'speaker4']);

/**
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @param {number} index
 * @param {string|undefined} baseUrl
 * @returns {import('./types.js').ArrayObject|undefined}
 */
export function readFourChannelArray(report, obj, path, index, baseUrl) {
  const d = SCENE_DEFAULTS.fourChannelArray;
  const before = report.errorCount();
  const name = readName(report, obj, path, { type: 'fourChannelArray', index });
  const center = readPoint(report, obj, 'center', path, ' — arrays use "center", mono objects "position"');
  const centerDistance = readNumber(report, obj, 'centerDistance', path, { fallback: d.centerDistance, greaterThan: 0 });
  if (centerDistance !== undefined && centerDistance > SCENE_LIMITS.maxCenterDistance) {
    report.warning(memberPath(path, 'centerDistance'), `centerDistance ${centerDistance} m: the capsules of one array ` +
      'are normally centimetres to a metre from its centre');
  }
  const rotation = readRotation(report, obj, path);
  const directivity = readDirectivity(report, obj, path, d.directivity);
  const gain = readGain(report, obj, path, d.gain);
  const nfc = readNfc(report, obj, path, d.nfc);
  const distGain = readDistGain(report, obj, path, d.distGain);
  const source = readFile(report, obj, path, baseUrl);
  const channelMapping = readChannelMapping(report, obj, path);
  warnUnknownFields(report, obj, path, ARRAY_FIELDS, 'a fourChannelArray', {
    position: 'center', nfc: 'NFC', rotation: 'orientation', centerdistance: 'centerDistance',
  });
  if (report.errorCount() > before) return undefined;
  return {
    type: 'fourChannelArray', id: `obj${index}`, name, center, centerDistance, rotation, directivity, gain, nfc,
    distGain, file: source.file, url: source.url, channelMapping,
  };
}

/**
 * The array turns about z only, so `orientation.azim` is all that counts.
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @returns {number|undefined}
 */
function readRotation(report, obj, path) {
  const found = readObject(report, obj, 'orientation', path, { shape: '{"azim": …} (degrees)' });
  if (found === null) return SCENE_DEFAULTS.fourChannelArray.rotation;
  if (found === undefined) return undefined;
  const at = memberPath(path, 'orientation');
  const azim = readNumber(report, found, 'azim', at, { fallback: SCENE_DEFAULTS.fourChannelArray.rotation });
  if (hasField(found, 'elev')) {
    report.warningAtKey(memberPath(at, 'elev'), 'elev ignored: the four speakers of an array lie in a horizontal circle');
  }
  warnUnknownFields(report, found, at, ['azim', 'elev'], 'an array orientation', { azimuth: 'azim' });
  return azim;
}

/**
 * {"speaker1": 1, …, "speaker4": 4} in the file (1-based channels) -> [0, 1, 2, 3].
 * @param {import('./report.js').Report} report
 * @param {Record<string, unknown>} obj
 * @param {string} path
 * @returns {[number, number, number, number]|undefined}
 */
function readChannelMapping(report, obj, path) {
  const found = readObject(report, obj, 'channelMapping', path, { shape: '{"speaker1": 1, "speaker2": 2, "speaker3": 3, "speaker4": 4}' });
  if (found === null) return [...SCENE_DEFAULTS.fourChannelArray.channelMapping];
  if (found === undefined) return undefined;
  const at = memberPath(path, 'channelMapping');
  const before = report.errorCount();
  /** @type {number[]} */
  const mapping = [];
  /** @type {Map<number, string>} */
  const usedBy = new Map();
  for (const key of SPEAKER_KEYS) {
    if (!hasField(found, key)) {
      report.error(memberPath(at, key), `missing "${key}": every speaker needs a file channel 1, 2, 3 or 4`);
      continue;
    }
    const channel = found[key];
    if (typeof channel !== 'number' || !Number.isInteger(channel) || channel < 1 || channel > 4) {
      const hint = channel === 0 ? ' (channels count from 1)' : '';
      report.error(memberPath(at, key), `expected a channel number 1, 2, 3 or 4, got ${describeValue(channel)}${hint}`);
      continue;
    }
    if (usedBy.has(channel)) {
      report.error(memberPath(at, key), `channel ${channel} feeds both ${usedBy.get(channel)} and ${key}: ` +
        'each of the channels 1..4 must feed exactly one speaker');
      continue;
    }
    usedBy.set(channel, key);
    mapping.push(channel - 1);
  }
  warnUnknownFields(report, found, at, SPEAKER_KEYS, 'channelMapping');
  if (report.errorCount() > before) return undefined;
  return /** @type {[number, number, number, number]} */ (mapping);
}
