// Sound-field rotation as a grid of GainNodes: one per entry of each per-degree block from
// src/ambisonics/rotation.js (entries that are zero now can be non-zero after the next head turn,
// so every entry of a block gets a node). Channels outside every block (W, and Z in mixed order)
// go straight from their encoder bus to their rotator bus. Unlike JSAmbisonics' sceneRotator,
// every coefficient change is a ramp.
import { SmoothParam } from './smoothParam.js';

/** @typedef {import('../ambisonics/rotation.js').RotationBlock} RotationBlock */

export class Rotator {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {number} channels
   * @param {RotationBlock[]} blocks  the initial rotation; fixes the structure for good
   */
  constructor(ctx, registry, channels, blocks) {
    this.registry = registry;
    /** @type {AudioNode[]} */
    this.nodes = [];
    /** rotator buses: one mono sum per channel, read by the decoder */
    this.outputs = [];
    for (let c = 0; c < channels; c++) {
      this.outputs.push(this.track(registry.add('rotatorBuses', ctx.createGain())));
    }
    /** @type {AudioNode[][]} nodes each encoder bus must feed, by input channel */
    this.targets = Array.from({ length: channels }, () => []);
    const covered = new Uint8Array(channels);
    /** @type {SmoothParam[][]} per block, row-major like its matrix */
    this.entries = [];
    for (const { channels: chans, matrix } of blocks) {
      const k = chans.length;
      const params = [];
      for (let i = 0; i < k; i++) {
        covered[chans[i]] = 1;
        for (let j = 0; j < k; j++) {
          const g = this.track(registry.add('rotatorGains', ctx.createGain()));
          params.push(new SmoothParam(g.gain, matrix[i * k + j]));
          this.targets[chans[j]].push(g);
          g.connect(this.outputs[chans[i]]);
        }
      }
      this.entries.push(params);
    }
    for (let c = 0; c < channels; c++) if (!covered[c]) this.targets[c].push(this.outputs[c]);
  }

  /**
   * @template {AudioNode} T
   * @param {T} node
   * @returns {T}
   */
  track(node) {
    this.nodes.push(node);
    return node;
  }

  /**
   * Nodes that encoder bus `channel` connects to.
   * @param {number} channel
   * @returns {AudioNode[]}
   */
  inputTargets(channel) {
    return this.targets[channel];
  }

  /**
   * @param {RotationBlock[]} blocks  same structure as at construction
   * @param {number} time
   * @param {number} duration  ramp length; 0 jumps (for a rotator nobody hears yet)
   */
  update(blocks, time, duration) {
    if (blocks.length !== this.entries.length) {
      throw new RangeError(`Rotator: expected ${this.entries.length} blocks, got ${blocks.length}`);
    }
    blocks.forEach(({ matrix }, b) => {
      const params = this.entries[b];
      for (let e = 0; e < params.length; e++) {
        if (duration > 0) params[e].rampTo(matrix[e], time, duration);
        else params[e].jumpTo(matrix[e], time);
      }
    });
  }

  dispose() {
    this.registry.releaseAll(this.nodes);
    this.nodes = [];
  }
}
