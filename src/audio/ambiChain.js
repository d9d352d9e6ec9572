// Rotator plus binaural decoder for one Ambisonics type and order. An HRTF (or decoder method)
// change swaps only the decoder: a second set of convolvers runs in parallel on the same rotator
// buses for one crossfade, then the old one is disposed.
import { Rotator } from './rotator.js';
import { BinauralDecoder } from './binauralDecoder.js';
import { decoderBuffers } from './decoderBuffers.js';
import { rotationBlocks } from '../ambisonics/rotation.js';

/** s of margin on top of filter latencies: two render quanta at 44.1 kHz */
export const SAFETY = 256 / 44100;

export class AmbiChain {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {{type:import('../acoustics/types.js').AmbiType, order:number, channels:number}} layout
   * @param {import('../hrtf/types.js').DecoderFilters} filters
   * @param {ArrayLike<number>} rotation  R_head transposed, row-major: the field rotation
   * @param {AudioNode} destination  where the decoder output goes (the master gain)
   * @param {number} initialGain  1, or 0 for a chain that will fade in
   */
  constructor(ctx, registry, layout, filters, rotation, destination, initialGain) {
    this.ctx = ctx;
    this.registry = registry;
    this.type = layout.type;
    this.order = layout.order;
    this.channels = layout.channels;
    this.destination = destination;
    checkMatch(layout, filters);
    this.rotator = new Rotator(ctx, registry, layout.channels, rotationBlocks(layout.type, layout.order, rotation));
    this.decoder = this.makeDecoder(filters, initialGain);
    /** @type {{decoder: BinauralDecoder, at: number}[]} decoders fading out, disposed after `at` */
    this.retiring = [];
    /** @type {AudioNode|null} */
    this.tap = null;
  }

  /**
   * @param {import('../hrtf/types.js').DecoderFilters} filters
   * @param {number} gain
   */
  makeDecoder(filters, gain) {
    const decoder = new BinauralDecoder(this.ctx, this.registry, decoderBuffers(this.ctx, filters), this.rotator.outputs, gain);
    decoder.output.connect(this.destination);
    return decoder;
  }

  /**
   * @param {ArrayLike<number>} rotation
   * @param {number} time
   * @param {number} duration
   */
  rotate(rotation, time, duration) {
    this.rotator.update(rotationBlocks(this.type, this.order, rotation), time, duration);
  }

  /**
   * Crossfade to new decoder filters (same type and order).
   * @param {import('../hrtf/types.js').DecoderFilters} filters
   * @param {number} time
   * @param {number} fadeTime
   */
  swapDecoder(filters, time, fadeTime) {
    checkMatch(this, filters);
    const next = this.makeDecoder(filters, 0);
    // New convolvers start from an empty state: their first filter length of output is the
    // onset of the filters, so the crossfade waits until they are filled.
    const start = time + next.latency + SAFETY;
    const level = this.level;
    this.decoder.fade.rampTo(0, start, fadeTime);
    next.fade.rampTo(level, start, fadeTime);
    this.retiring.push({ decoder: this.decoder, at: this.decoder.fade.lastTime });
    this.decoder = next;
  }

  /** s before a signal entering the rotator now has fully left the decoder */
  get latency() {
    return this.decoder.latency;
  }

  /** the fade level the live decoder is heading for */
  get level() {
    return this.decoder.fade.target;
  }

  /**
   * Fade the whole chain (every decoder it has) in or out.
   * @param {number} value
   * @param {number} time
   * @param {number} duration
   * @returns {number} the time the fade ends
   */
  fadeTo(value, time, duration) {
    this.decoder.fade.rampTo(value, time, duration);
    return this.decoder.fade.lastTime;
  }

  /**
   * Dispose the decoders whose fade-out has ended.
   * @param {number} time
   * @returns {boolean} true while a decoder is still fading out
   */
  collect(time) {
    this.retiring = this.retiring.filter(({ decoder, at }) => {
      if (at > time) return true;
      decoder.dispose();
      return false;
    });
    return this.retiring.length > 0;
  }

  /**
   * Also feed the rotated (head-relative) Ambisonics stream to `merger` inputs first..first+C-1.
   * @param {AudioNode} merger
   * @param {number} first
   */
  connectTap(merger, first) {
    this.rotator.outputs.forEach((bus, c) => bus.connect(merger, 0, first + c));
    this.tap = merger;
  }

  dispose() {
    for (const { decoder } of this.retiring) decoder.dispose();
    this.retiring = [];
    this.decoder.dispose();
    this.rotator.dispose();
  }
}

/**
 * @param {{type:string, order:number, channels:number}} layout
 * @param {import('../hrtf/types.js').DecoderFilters} filters
 */
function checkMatch(layout, filters) {
  if (!filters || filters.type !== layout.type || filters.order !== layout.order || filters.channels !== layout.channels) {
    const got = filters ? `${filters.type} order ${filters.order} (${filters.channels} channels)` : String(filters);
    throw new RangeError(`decoder filters are for ${got}, the graph is ${layout.type} order ${layout.order} (${layout.channels} channels)`);
  }
}
