// The true length of an Ogg Vorbis or Opus file, from the granule position of its last page.
// Needed because node-web-audio-api 1.0.9 (symphonia) ignores the end trim that the last granule
// position encodes and returns up to a block of extra samples (measured: +192 to +960 frames on an
// 8 s, 48 kHz loop), which would put a gap at every loop point.

/**
 * @typedef {object} OggLength
 * @property {'vorbis'|'opus'} codec
 * @property {number} frames      PCM frames at `sampleRate`, pre-skip removed
 * @property {number} sampleRate  Hz of `frames` (Opus granules always count 48 kHz)
 */

/**
 * @param {Uint8Array|ArrayBuffer} input  the whole file
 * @returns {OggLength}
 */
export function oggLength(input) {
  const bytes = input instanceof Uint8Array ? input : new Uint8Array(input);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let serial = null;
  let first = null;
  let granule = -1n;
  for (let p = 0; p + 27 <= bytes.length;) {
    if (view.getUint32(p, false) !== 0x4f676753) throw new Error(`oggLength: no Ogg page at byte ${p} (not an Ogg file, or damaged)`);
    const segments = bytes[p + 26];
    if (p + 27 + segments > bytes.length) break;
    let body = 0;
    for (let i = 0; i < segments; i++) body += bytes[p + 27 + i];
    const pageSerial = view.getUint32(p + 14, true);
    const start = p + 27 + segments;
    if (serial === null) { serial = pageSerial; first = bytes.subarray(start, start + body); }
    const g = view.getBigInt64(p + 6, true);
    // -1 marks a page on which no packet ends; only the first logical stream counts.
    if (pageSerial === serial && g !== -1n) granule = g;
    p = start + body;
  }
  if (!first) throw new Error('oggLength: empty file');
  const text = (at, n) => String.fromCharCode(...first.subarray(at, at + n));
  if (first[0] === 1 && text(1, 6) === 'vorbis') {
    const sampleRate = new DataView(first.buffer, first.byteOffset).getUint32(12, true);
    return { codec: 'vorbis', frames: Math.max(0, Number(granule)), sampleRate };
  }
  if (text(0, 8) === 'OpusHead') {
    const preSkip = first[10] | (first[11] << 8);
    return { codec: 'opus', frames: Math.max(0, Number(granule) - preSkip), sampleRate: 48000 };
  }
  throw new Error('oggLength: the first Ogg stream is neither Vorbis nor Opus');
}

/**
 * How many frames a decode of this file into a context at `contextRate` should keep.
 * @param {Uint8Array|ArrayBuffer} input
 * @param {number} contextRate  Hz
 * @returns {number}
 */
export function oggDecodedFrames(input, contextRate) {
  const { frames, sampleRate } = oggLength(input);
  return Math.round(frames * contextRate / sampleRate);
}
