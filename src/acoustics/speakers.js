// Turns scene objects into virtual loudspeakers (paper §III: every capsule becomes one speaker) and
// the list of sound files the engine must decode, one per distinct URL.

import { DEG, isFiniteVec3, unitFromAngles } from './vec3.js';
import { arrayNormalisation } from './arrayNormalisation.js';

/** @typedef {import('./types.js').VirtualSpeaker} VirtualSpeaker */
/** @typedef {import('../scene/types.js').Scene} Scene */
/** @typedef {import('../scene/types.js').SceneObject} SceneObject */
/** @typedef {import('../scene/types.js').ArrayObject} ArrayObject */

/** Channels a file must have for an object of each type. */
const CHANNELS_BY_TYPE = { mono: 1, fourChannelArray: 4 };

/**
 * @param {Scene} scene normalised scene (src/scene/types.js)
 * @returns {{speakers: VirtualSpeaker[], buffers: {url:string, channels:number}[]}}
 */
export function speakersFromScene(scene) {
  if (!scene || !Array.isArray(scene.objects)) {
    throw new TypeError('speakersFromScene: expected a normalised scene with an `objects` array');
  }
  scene.objects.forEach(checkObject);

  /** @type {{url:string, channels:number}[]} */
  const buffers = [];
  /** @type {Map<string, number>} */
  const bufferIndex = new Map();
  for (const o of scene.objects) {
    const need = CHANNELS_BY_TYPE[o.type];
    const i = bufferIndex.get(o.url);
    if (i === undefined) {
      bufferIndex.set(o.url, buffers.length);
      buffers.push({ url: o.url, channels: need });
    } else {
      buffers[i].channels = Math.max(buffers[i].channels, need);
    }
  }

  const arrays = /** @type {ArrayObject[]} */ (scene.objects.filter((o) => o.type === 'fourChannelArray'));
  const weights = arrayNormalisation(arrays.map((a) => a.center));
  /** @type {Map<string, number>} */
  const weightOf = new Map(arrays.map((a, i) => [a.id, weights[i]]));

  /** @type {VirtualSpeaker[]} */
  const speakers = [];
  for (const o of scene.objects) {
    const common = {
      objectId: o.id,
      name: o.name,
      bufferIndex: bufferIndex.get(o.url),
      directivity: o.directivity,
      distGain: { a: o.distGain.a, g0: o.distGain.g0 },
      nfc: o.nfc,
    };
    if (o.type === 'mono') {
      speakers.push({
        ...common,
        id: o.id,
        channel: 0,
        position: { ...o.position },
        facing: unitFromAngles(o.orientation.azim * DEG, o.orientation.elev * DEG),
        gain: o.gain,
      });
    } else {
      const gain = o.gain * weightOf.get(o.id);
      for (let k = 0; k < 4; k++) {
        const u = unitFromAngles((o.rotation + 90 * k) * DEG, 0);
        speakers.push({
          ...common,
          id: `${o.id}.s${k + 1}`,
          name: `${o.name} ${k + 1}`,
          channel: o.channelMapping[k],
          position: {
            x: o.center.x + o.centerDistance * u.x,
            y: o.center.y + o.centerDistance * u.y,
            z: o.center.z + o.centerDistance * u.z,
          },
          facing: u,
          gain,
        });
      }
    }
  }
  return { speakers, buffers };
}

/**
 * The parser validates scenes; this repeats the checks that would otherwise surface as NaN in the
 * audio graph, so a hand-built or stale scene fails here with its object named.
 * @param {SceneObject} o
 * @param {number} index
 */
function checkObject(o, index) {
  const where = `speakersFromScene: object ${index} (${o && o.id})`;
  if (!o || !(o.type in CHANNELS_BY_TYPE)) throw new TypeError(`${where}: unknown type ${o && o.type}`);
  if (typeof o.url !== 'string' || o.url === '') throw new TypeError(`${where}: url must be a non-empty string`);
  if (!(o.gain >= 0) || !Number.isFinite(o.gain)) throw new RangeError(`${where}: gain must be finite and >= 0, got ${o.gain}`);
  if (!(o.directivity >= 0 && o.directivity <= 1)) {
    throw new RangeError(`${where}: directivity must be in [0, 1], got ${o.directivity}`);
  }
  if (!o.distGain || !(o.distGain.a > 0) || !Number.isFinite(o.distGain.a) || !(o.distGain.g0 >= 0) || !Number.isFinite(o.distGain.g0)) {
    throw new RangeError(`${where}: distGain needs a > 0 and g0 >= 0, got ${JSON.stringify(o.distGain)}`);
  }
  if (o.type === 'mono') {
    if (!isFiniteVec3(o.position)) throw new RangeError(`${where}: position must have finite x, y, z`);
    if (!o.orientation || !Number.isFinite(o.orientation.azim) || !Number.isFinite(o.orientation.elev)) {
      throw new RangeError(`${where}: orientation needs finite azim and elev (degrees)`);
    }
  } else {
    if (!isFiniteVec3(o.center)) throw new RangeError(`${where}: center must have finite x, y, z`);
    if (!(o.centerDistance > 0) || !Number.isFinite(o.centerDistance)) {
      throw new RangeError(`${where}: centerDistance must be > 0 m, got ${o.centerDistance}`);
    }
    if (!Number.isFinite(o.rotation)) throw new RangeError(`${where}: rotation must be finite (degrees)`);
    const m = o.channelMapping;
    if (!Array.isArray(m) || m.length !== 4 || !m.every((c) => Number.isInteger(c) && c >= 0 && c < 4)) {
      throw new RangeError(`${where}: channelMapping must be four 0-based channels 0..3, got ${JSON.stringify(m)}`);
    }
  }
}
