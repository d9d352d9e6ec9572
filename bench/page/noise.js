// Looping white noise for every object: the content does not change the cost of a Web Audio graph,
// so one buffer per context is shared by all sources.

/**
 * @param {BaseAudioContext} ctx
 * @param {number} [seconds]
 * @returns {AudioBuffer}
 */
export function noiseBuffer(ctx, seconds = 1) {
  const n = Math.round(seconds * ctx.sampleRate);
  const buffer = ctx.createBuffer(1, n, ctx.sampleRate);
  const x = buffer.getChannelData(0);
  // xorshift32: reproducible without Math.random.
  let s = 0x9e3779b9;
  for (let i = 0; i < n; i++) {
    s ^= s << 13; s ^= s >>> 17; s ^= s << 5;
    x[i] = ((s >>> 0) / 4294967296 - 0.5) * 0.5;
  }
  return buffer;
}
