// SH-domain binaural decoder: channel c of the rotated stream is convolved with a stereo buffer
// (its left and right filter) and all convolvers sum on one stereo fade gain. The fade gain is
// the crossfade point when the HRTF or the Ambisonics order changes.
import { SmoothParam } from './smoothParam.js';

export class BinauralDecoder {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {AudioBuffer[]} buffers  from decoderBuffers(), one per channel
   * @param {AudioNode[]} inputs     rotator buses, one per channel
   * @param {number} initialGain     1 for the first decoder, 0 for one that will fade in
   */
  constructor(ctx, registry, buffers, inputs, initialGain) {
    if (buffers.length !== inputs.length) {
      throw new RangeError(`BinauralDecoder: ${buffers.length} filter pairs for ${inputs.length} channels`);
    }
    this.registry = registry;
    this.inputs = inputs;
    /** s until a signal arriving now has passed through the filters completely */
    this.latency = Math.max(0, ...buffers.map((b) => b.length)) / ctx.sampleRate;
    const fade = registry.add('output', ctx.createGain());
    this.output = fade;
    this.fade = new SmoothParam(fade.gain, initialGain, { min: 0, max: 1 });
    /** @type {ConvolverNode[]} */
    this.convolvers = buffers.map((buffer, c) => {
      const conv = registry.add('convolvers', ctx.createConvolver());
      // normalize must be off before the buffer is set: the buffer is scaled at assignment time.
      conv.normalize = false;
      conv.buffer = buffer;
      inputs[c].connect(conv);
      conv.connect(fade);
      return conv;
    });
  }

  dispose() {
    this.convolvers.forEach((conv, c) => this.inputs[c].disconnect(conv));
    this.registry.releaseAll(this.convolvers);
    this.registry.release(this.output);
    this.convolvers = [];
  }
}
