// Decodes an audio file in a context and trims what the decoder padded: some decoders
// (node-web-audio-api 1.0.9 with Vorbis) return a few hundred frames too many, which would put a
// gap at every loop point. An OGG file states its true length; everything else is kept as is.
import { oggDecodedFrames } from './ogg-length.js';

/**
 * @param {BaseAudioContext} ctx
 * @param {Uint8Array} bytes the whole file
 * @returns {Promise<AudioBuffer>}
 */
export async function decodeAudioFile(ctx, bytes) {
  const copy = /** @type {ArrayBuffer} */ (bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  const decoded = await ctx.decodeAudioData(copy);
  let frames = decoded.length;
  if (isOgg(bytes)) {
    try {
      frames = Math.min(frames, oggDecodedFrames(bytes, decoded.sampleRate));
    } catch {
      // A stream whose length we cannot read stays as decoded.
    }
  }
  if (frames >= decoded.length || frames < 1) return decoded;
  const trimmed = ctx.createBuffer(decoded.numberOfChannels, frames, decoded.sampleRate);
  for (let c = 0; c < decoded.numberOfChannels; c++) trimmed.getChannelData(c).set(decoded.getChannelData(c).subarray(0, frames));
  return trimmed;
}

/** @param {Uint8Array} b */
function isOgg(b) {
  return b.length > 4 && b[0] === 0x4f && b[1] === 0x67 && b[2] === 0x67 && b[3] === 0x53; // "OggS"
}
