// RIFF/WAVE reading and writing, with no dependency so the offline renderer, the scene builder and
// the browser can share it. Layout follows Microsoft's "Multiple channel audio data and WAVE files"
// (WAVEFORMATEXTENSIBLE) and the original RIFF/WAVE spec.

import {
  WAVE_FORMAT_PCM, WAVE_FORMAT_IEEE_FLOAT, WAVE_FORMAT_EXTENSIBLE, subFormatGuid, formatFromGuid,
} from './wav-format.js';

/** @typedef {'pcm16'|'pcm24'|'float32'} WavFormat */

/**
 * @typedef {object} WavEncodeReport
 * @property {Uint8Array} bytes      the complete file
 * @property {number} nonFinite      NaN/±Infinity samples, written as 0
 * @property {number} clipped        PCM samples outside the representable range, clipped
 */

const FORMATS = {
  pcm16: { bits: 16, float: false },
  pcm24: { bits: 24, float: false },
  float32: { bits: 32, float: true },
};

// RIFF sizes are unsigned 32-bit: a larger file needs RF64, which we do not write.
const MAX_RIFF_BYTES = 0xffffffff;

/**
 * Encode channels as a WAV file.
 * PCM is scaled by 2^(bits-1) and rounded to nearest without dither, clipped to the integer range
 * (so +1.0 becomes the largest code, (2^(bits-1)-1)/2^(bits-1)). Float is written as given.
 * WAVE_FORMAT_EXTENSIBLE is used for float and for more than two channels, plain PCM otherwise.
 * @param {Float32Array[]|Float64Array[]} channels  one array per channel, equal lengths
 * @param {number} sampleRate  Hz, positive integer
 * @param {{format?: WavFormat}} [options]
 * @returns {Uint8Array}
 */
export function encodeWav(channels, sampleRate, options = {}) {
  return encodeWavReport(channels, sampleRate, options).bytes;
}

/**
 * Same as encodeWav, and also says how many samples were non-finite or clipped.
 * @param {Float32Array[]|Float64Array[]} channels
 * @param {number} sampleRate
 * @param {{format?: WavFormat}} [options]
 * @returns {WavEncodeReport}
 */
export function encodeWavReport(channels, sampleRate, options = {}) {
  const format = options.format ?? 'pcm16';
  const spec = FORMATS[format];
  if (!spec) {
    throw new Error(`encodeWav: format must be 'pcm16', 'pcm24' or 'float32', got ${JSON.stringify(format)}`);
  }
  checkChannels(channels);
  if (!Number.isInteger(sampleRate) || sampleRate <= 0 || sampleRate > MAX_RIFF_BYTES) {
    throw new Error(`encodeWav: sampleRate must be a positive integer (Hz), got ${sampleRate}`);
  }

  const nch = channels.length;
  const frames = channels[0].length;
  const bytesPerSample = spec.bits / 8;
  const blockAlign = nch * bytesPerSample;
  const extensible = spec.float || nch > 2;
  const fmtSize = extensible ? 40 : 16;
  const factSize = spec.float ? 12 : 0; // fact chunk: required for non-PCM data
  const dataBytes = frames * blockAlign;
  const pad = dataBytes % 2; // chunks are word-aligned
  const total = 12 + 8 + fmtSize + factSize + 8 + dataBytes + pad;
  if (total > MAX_RIFF_BYTES || sampleRate * blockAlign > MAX_RIFF_BYTES) {
    throw new Error(`encodeWav: ${total} bytes do not fit a RIFF file (4 GiB limit)`);
  }

  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  let p = 0;
  const tag = (s) => { for (let i = 0; i < 4; i++) bytes[p++] = s.charCodeAt(i); };
  const u16 = (v) => { view.setUint16(p, v, true); p += 2; };
  const u32 = (v) => { view.setUint32(p, v, true); p += 4; };

  tag('RIFF'); u32(total - 8); tag('WAVE');
  tag('fmt '); u32(fmtSize);
  u16(extensible ? WAVE_FORMAT_EXTENSIBLE : WAVE_FORMAT_PCM);
  u16(nch); u32(sampleRate); u32(sampleRate * blockAlign); u16(blockAlign); u16(spec.bits);
  if (extensible) {
    u16(22); // cbSize: the extension's length
    u16(spec.bits); // wValidBitsPerSample
    u32(channelMask(nch));
    bytes.set(subFormatGuid(spec.float ? WAVE_FORMAT_IEEE_FLOAT : WAVE_FORMAT_PCM), p); p += 16;
  }
  if (spec.float) { tag('fact'); u32(4); u32(frames); }
  tag('data'); u32(dataBytes);

  const counts = spec.float
    ? writeFloat32(view, p, channels, frames)
    : writePcm(view, p, channels, frames, spec.bits);
  return { bytes, ...counts };
}

/**
 * Decode a WAV file: PCM 16/24/32-bit, IEEE float 32/64-bit, plain or WAVE_FORMAT_EXTENSIBLE.
 * Integers are divided by 2^(bits-1). A data chunk cut short (a crashed or streaming writer) is
 * read up to its last whole frame.
 * @param {Uint8Array|ArrayBuffer} input
 * @returns {{sampleRate:number, channels:Float32Array[]}}
 */
export function decodeWav(input) {
  const bytes = toBytes(input);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const id = (at) => String.fromCharCode(bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]);
  if (bytes.length < 12) throw new Error(`decodeWav: ${bytes.length} bytes is too short for a WAV file`);
  const riff = id(0);
  if (riff === 'RIFX') throw new Error('decodeWav: big-endian RIFX files are not supported');
  if (riff === 'RF64' || riff === 'BW64') throw new Error(`decodeWav: ${riff} (files over 4 GiB) is not supported`);
  if (riff !== 'RIFF' || id(8) !== 'WAVE') {
    throw new Error('decodeWav: not a WAV file (expected "RIFF....WAVE" at the start)');
  }

  let fmt = null;
  let data = null;
  for (let p = 12; p + 8 <= bytes.length;) {
    const name = id(p);
    const size = view.getUint32(p + 4, true);
    const body = p + 8;
    if (name === 'fmt ') fmt = readFmt(view, body, Math.min(size, bytes.length - body));
    if (name === 'data') { data = { at: body, size: Math.min(size, bytes.length - body) }; break; }
    p = body + size + (size % 2);
  }
  if (!fmt) throw new Error('decodeWav: no "fmt " chunk before the audio data');
  if (!data) throw new Error('decodeWav: no "data" chunk');

  const { channels: nch, bits, float } = fmt;
  const bytesPerSample = bits / 8;
  const frames = Math.floor(data.size / (nch * bytesPerSample));
  const out = Array.from({ length: nch }, () => new Float32Array(frames));
  const read = sampleReader(view, bits, float);
  let q = data.at;
  for (let i = 0; i < frames; i++) {
    for (let c = 0; c < nch; c++) { out[c][i] = read(q); q += bytesPerSample; }
  }
  return { sampleRate: fmt.sampleRate, channels: out };
}

function checkChannels(channels) {
  if (!Array.isArray(channels) || channels.length === 0) {
    throw new Error('encodeWav: channels must be a non-empty array of Float32Array');
  }
  if (channels.length > 65535) throw new Error(`encodeWav: ${channels.length} channels exceed the 65535 a WAV holds`);
  channels.forEach((ch, c) => {
    if (!(ch instanceof Float32Array || ch instanceof Float64Array)) {
      throw new Error(`encodeWav: channel ${c} is not a Float32Array or Float64Array`);
    }
    if (ch.length !== channels[0].length) {
      throw new Error(`encodeWav: channel ${c} has ${ch.length} samples, channel 0 has ${channels[0].length}`);
    }
  });
}

// Mono = front centre, stereo = front left + right; more channels (Ambisonics, microphone arrays)
// carry no loudspeaker meaning, which the spec spells as mask 0.
function channelMask(nch) {
  if (nch === 1) return 0x4;
  if (nch === 2) return 0x3;
  return 0;
}

function writePcm(view, start, channels, frames, bits) {
  const scale = 2 ** (bits - 1);
  const max = scale - 1;
  const bytesPerSample = bits / 8;
  let nonFinite = 0;
  let clipped = 0;
  let p = start;
  for (let i = 0; i < frames; i++) {
    for (let c = 0; c < channels.length; c++) {
      const x = channels[c][i];
      let v;
      if (!Number.isFinite(x)) { nonFinite++; v = 0; } else {
        v = Math.round(x * scale);
        if (v > max) { v = max; clipped++; } else if (v < -scale) { v = -scale; clipped++; }
      }
      if (bits === 16) view.setInt16(p, v, true);
      else { view.setUint8(p, v & 0xff); view.setInt16(p + 1, v >> 8, true); }
      p += bytesPerSample;
    }
  }
  return { nonFinite, clipped };
}

function writeFloat32(view, start, channels, frames) {
  let nonFinite = 0;
  let p = start;
  for (let i = 0; i < frames; i++) {
    for (let c = 0; c < channels.length; c++) {
      let x = channels[c][i];
      if (!Number.isFinite(x)) { nonFinite++; x = 0; }
      view.setFloat32(p, x, true);
      p += 4;
    }
  }
  return { nonFinite, clipped: 0 };
}

function readFmt(view, at, size) {
  if (size < 16) throw new Error(`decodeWav: "fmt " chunk of ${size} bytes is too short (needs 16)`);
  let tag = view.getUint16(at, true);
  const channels = view.getUint16(at + 2, true);
  const sampleRate = view.getUint32(at + 4, true);
  const blockAlign = view.getUint16(at + 12, true);
  const bits = view.getUint16(at + 14, true);
  if (tag === WAVE_FORMAT_EXTENSIBLE) {
    if (size < 40) throw new Error(`decodeWav: WAVE_FORMAT_EXTENSIBLE "fmt " chunk of ${size} bytes (needs 40)`);
    const guid = new Uint8Array(view.buffer, view.byteOffset + at + 24, 16);
    tag = formatFromGuid(guid);
    if (tag === null) throw new Error('decodeWav: WAVE_FORMAT_EXTENSIBLE sub-format is neither PCM nor IEEE float');
  }
  if (channels === 0) throw new Error('decodeWav: the file declares 0 channels');
  if (sampleRate === 0) throw new Error('decodeWav: the file declares a sample rate of 0 Hz');
  let float;
  if (tag === WAVE_FORMAT_PCM) {
    if (![16, 24, 32].includes(bits)) {
      throw new Error(`decodeWav: ${bits}-bit PCM is not supported (16, 24 or 32-bit PCM; 32 or 64-bit float)`);
    }
    float = false;
  } else if (tag === WAVE_FORMAT_IEEE_FLOAT) {
    if (bits !== 32 && bits !== 64) throw new Error(`decodeWav: ${bits}-bit float is not supported (32 or 64)`);
    float = true;
  } else {
    throw new Error(`decodeWav: format tag 0x${tag.toString(16).padStart(4, '0')} is not supported (PCM or IEEE float only)`);
  }
  if (blockAlign !== channels * bits / 8) {
    throw new Error(`decodeWav: block align ${blockAlign} does not match ${channels} channels of ${bits} bits`);
  }
  return { channels, sampleRate, bits, float };
}

function sampleReader(view, bits, float) {
  if (float) return bits === 32 ? (p) => view.getFloat32(p, true) : (p) => view.getFloat64(p, true);
  if (bits === 16) return (p) => view.getInt16(p, true) / 32768;
  if (bits === 24) return (p) => (view.getUint8(p) + (view.getInt16(p + 1, true) * 256)) / 8388608;
  return (p) => view.getInt32(p, true) / 2147483648;
}

function toBytes(input) {
  if (input instanceof Uint8Array) return input;
  if (input instanceof ArrayBuffer) return new Uint8Array(input);
  if (ArrayBuffer.isView(input)) return new Uint8Array(input.buffer, input.byteOffset, input.byteLength);
  throw new Error('decodeWav: expected a Uint8Array or ArrayBuffer');
}
