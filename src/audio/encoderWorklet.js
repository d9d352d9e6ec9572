// The 'worklet' encoder of one path set: lanes -> ChannelMergers -> one encoder AudioWorkletNode
// -> encoder buses. Path chains hand their last node to connectPath() and their gains (and NFC
// distance) to writePath(); PathSet sends all of a tick in one message (commit).
import { encoderLayout, NFC_START_DISTANCE, NFC_MIN_DISTANCE } from './encoderLayout.js';
import { EncoderRamps } from './encoderRamps.js';
import { LANES_PER_MERGER } from '../plan/nodeCounts.js';

export class WorkletEncoder {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {{nfc:boolean}[]} paths
   * @param {ArrayLike<number>} degrees  SH degree per channel
   * @param {AudioNode[]} buses          one per channel
   * @param {(layout: import('./encoderLayout.js').EncoderLayout) => AudioWorkletNode} createNode
   */
  constructor(ctx, registry, paths, degrees, buses, createNode) {
    this.registry = registry;
    this.degrees = degrees;
    this.layout = encoderLayout(paths, degrees);
    /** @type {AudioNode[]} */
    this.nodes = [];
    this.mergers = this.layout.mergerSizes.map((n) => registry.add('encoderMergers', ctx.createChannelMerger(n)));
    this.nodes.push(...this.mergers);
    /** @type {AudioWorkletNode|null} */
    this.node = null;
    /** @type {EncoderRamps|null} */
    this.ramps = null;
    const { pairs, width } = this.layout;
    this.values = new Float32Array(width).fill(NFC_START_DISTANCE, pairs);
    if (paths.length === 0) return;
    const node = registry.add('encoderWorklets', createNode(this.layout));
    this.nodes.push(node);
    this.mergers.forEach((m, i) => m.connect(node, 0, i));
    buses.forEach((bus, c) => node.connect(bus, c, 0));
    this.node = node;
    this.ramps = new EncoderRamps(node.port, width, ctx.sampleRate, this.values);
  }

  /**
   * @param {number} i  path index
   * @param {AudioNode} last  the chain's last node (gain or low-pass); an NFC path's too, its
   *   filters run in the worklet
   */
  connectPath(i, last) {
    for (const lane of this.layout.pathLanes[i]) {
      last.connect(this.mergers[(lane / LANES_PER_MERGER) | 0], 0, lane % LANES_PER_MERGER);
    }
  }

  /**
   * Stage one path's gains: Y_c(direction), times the near-field weight for degree > 0; and, for
   * an NFC path, the distance its filters use.
   * @param {number} i
   * @param {ArrayLike<number>} sh
   * @param {number} near
   * @param {number} [distance]  m; NaN or Infinity keeps the last one
   */
  writePath(i, sh, near, distance = NaN) {
    const { pathOffset, pairChannel, pathDistance } = this.layout;
    for (let k = pathOffset[i]; k < pathOffset[i + 1]; k++) {
      const c = pairChannel[k];
      this.values[k] = this.degrees[c] > 0 ? sh[c] * near : sh[c];
    }
    // Non-finite stays non-finite here so the ramps keep the last distance, as SmoothParam would.
    if (pathDistance[i] >= 0) this.values[pathDistance[i]] = Number.isFinite(distance) ? Math.max(NFC_MIN_DISTANCE, distance) : NaN;
  }

  /**
   * Send the staged gains: a ramp, or a jump (duration 0) for a set that is still silent.
   * @param {number} time
   * @param {number} duration
   */
  commit(time, duration) {
    if (!this.ramps) return;
    if (duration > 0) this.ramps.rampTo(this.values, time, duration);
    else this.ramps.jumpTo(this.values, time);
  }

  /** @returns {Promise<void>} once the worklet holds every gain point sent so far */
  sync() { return this.ramps ? this.ramps.sync() : Promise.resolve(); }

  dispose() {
    // The processor stops (process() returns false) so the browser can collect it.
    if (this.ramps) this.ramps.dispose();
    this.registry.releaseAll(this.nodes);
    this.nodes = [];
    this.node = null;
    this.ramps = null;
  }
}
