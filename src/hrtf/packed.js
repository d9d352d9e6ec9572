// The compact HRIR format the app ships its defaults in, so the first page load needs no HDF5
// library. Layout (little-endian):
//   0  "WTHR"                 magic
//   4  uint32 version (1)
//   8  uint32 J               byte length of the JSON block
//  12  J bytes UTF-8 JSON     {meta, sampleRate, length, count, radius}, space-padded to a multiple of 4
//  ..  float32 azimuth[count], elevation[count], left[count*length], right[count*length]
//  end uint32 CRC-32 (IEEE) of every byte before it
// Directions are float32 on disk; readSofa already rounds them to float32, so SOFA → pack → unpack
// is bit-exact. The CRC catches garbling that would otherwise still pass as plausible numbers.

import { HrtfError } from './sofa/HrtfError.js';
import { validateHrirSet } from './sofa/validate.js';

/** @typedef {import('./types.js').HrirSet} HrirSet */

const MAGIC = [0x57, 0x54, 0x48, 0x52];
export const PACKED_VERSION = 1;
const MAX_JSON = 1 << 20;

/**
 * @param {Uint8Array} bytes
 * @returns {boolean}
 */
export function isPackedHrir(bytes) {
  return bytes instanceof Uint8Array && bytes.length >= 4 && MAGIC.every((b, i) => bytes[i] === b);
}

/**
 * @param {HrirSet} set  validated first: a packed file never holds what unpack would refuse
 * @returns {Uint8Array}
 */
export function packHrirSet(set) {
  validateHrirSet(set, 'HRIR set to pack');
  const header = { meta: set.meta, sampleRate: set.sampleRate, length: set.length, count: set.count, radius: set.radius };
  let json = JSON.stringify(header);
  let jsonBytes = new TextEncoder().encode(json);
  while (jsonBytes.length % 4 !== 0) {
    json += ' ';
    jsonBytes = new TextEncoder().encode(json);
  }
  const floats = 2 * set.count + 2 * set.count * set.length;
  const total = 12 + jsonBytes.length + 4 * floats + 4;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  out.set(MAGIC, 0);
  view.setUint32(4, PACKED_VERSION, true);
  view.setUint32(8, jsonBytes.length, true);
  out.set(jsonBytes, 12);
  let off = 12 + jsonBytes.length;
  for (const arr of [set.azimuth, set.elevation, set.left, set.right]) {
    for (let i = 0; i < arr.length; i++, off += 4) view.setFloat32(off, arr[i], true);
  }
  view.setUint32(off, crc32(out.subarray(0, off)), true);
  return out;
}

/**
 * @param {Uint8Array} bytes
 * @param {string} [name]  for messages
 * @returns {HrirSet}
 */
export function unpackHrirSet(bytes, name = 'packed HRIR file') {
  const fail = (msg) => { throw new HrtfError(`${name}: ${msg}`); };
  if (!(bytes instanceof Uint8Array)) fail('expected the file\'s bytes (Uint8Array)');
  if (!isPackedHrir(bytes)) fail('not a packed HRIR file (magic "WTHR" missing)');
  if (bytes.length < 16) fail(`truncated: ${bytes.length} bytes`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  if (version !== PACKED_VERSION) fail(`format version ${version} is not supported (this app reads version ${PACKED_VERSION})`);
  const jsonLength = view.getUint32(8, true);
  if (jsonLength > MAX_JSON || 12 + jsonLength + 4 > bytes.length) fail(`truncated or garbled: header claims ${jsonLength} bytes of metadata in a ${bytes.length}-byte file`);
  const stored = view.getUint32(bytes.length - 4, true);
  const actual = crc32(bytes.subarray(0, bytes.length - 4));
  if (stored !== actual) fail('checksum mismatch: the file is truncated or garbled');
  let header;
  try {
    header = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes.subarray(12, 12 + jsonLength)));
  } catch (e) {
    fail(`metadata block is not valid JSON (${e.message})`);
  }
  if (header == null || typeof header !== 'object') fail('metadata block is not an object');
  const { meta, sampleRate, length, count, radius } = header;
  if (!Number.isInteger(count) || count < 0 || !Number.isInteger(length) || length < 0) fail(`bad count/length in metadata (${count}, ${length})`);
  const floats = 2 * count + 2 * count * length;
  const expected = 12 + jsonLength + 4 * floats + 4;
  if (bytes.length !== expected) fail(`size ${bytes.length} bytes does not match ${count} directions × ${length} taps (${expected} bytes expected)`);
  let off = 12 + jsonLength;
  const read = (arr) => {
    for (let i = 0; i < arr.length; i++, off += 4) arr[i] = view.getFloat32(off, true);
    return arr;
  };
  const set = {
    sampleRate, length, count, radius,
    azimuth: read(new Float64Array(count)),
    elevation: read(new Float64Array(count)),
    left: read(new Float32Array(count * length)),
    right: read(new Float32Array(count * length)),
    meta: meta && typeof meta === 'object' ? meta : null,
  };
  return validateHrirSet(set, name);
}

let crcTable = null;

/**
 * CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as in zip and PNG.
 * @param {Uint8Array} bytes
 * @returns {number} unsigned 32-bit
 */
export function crc32(bytes) {
  if (!crcTable) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let crc = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) crc = crcTable[(crc ^ bytes[i]) & 0xff] ^ (crc >>> 8);
  return (crc ^ 0xffffffff) >>> 0;
}
