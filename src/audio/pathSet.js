// All path chains of one render plan plus the encoder buses they sum on. The buses' gains are the
// crossfade point when only the paths change (image order, NFC on/off): the rotator and decoder
// stay, the old and the new set overlap for one fade and the old set is then disposed.
import { PathChain } from './pathChain.js';
import { WorkletEncoder } from './encoderWorklet.js';
import { SmoothParam } from './smoothParam.js';
import { shBasis } from '../ambisonics/sh.js';
import { channelDegrees } from '../ambisonics/channels.js';

export class PathSet {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {import('../acoustics/types.js').RenderPlan} plan
   * @param {import('./sourceBank.js').SourceBank} sources
   * @param {{initialGain:number, createNfc?: ((maxDegree:number) => AudioWorkletNode)|null,
   *   createEncoder?: ((layout: import('./encoderLayout.js').EncoderLayout) => AudioWorkletNode)|null}} options
   *   createEncoder: needed when plan.settings.encoder is 'worklet'
   */
  constructor(ctx, registry, plan, sources, { initialGain, createNfc = null, createEncoder = null }) {
    const { type, order } = plan.settings;
    this.type = type;
    this.order = order;
    this.registry = registry;
    this.sources = sources;
    this.plan = plan;
    this.degrees = channelDegrees(type, order);
    if (this.degrees.length !== plan.channels) {
      throw new RangeError(`PathSet: ${type} order ${order} has ${this.degrees.length} channels, the plan says ${plan.channels}`);
    }
    /** @type {GainNode[]} */
    this.buses = [];
    /** @type {SmoothParam[]} */
    this.fades = [];
    for (let c = 0; c < plan.channels; c++) {
      const bus = registry.add('encoderBuses', ctx.createGain());
      this.buses.push(bus);
      this.fades.push(new SmoothParam(bus.gain, initialGain, { min: 0, max: 1 }));
    }
    /** @type {WorkletEncoder|null} */
    this.encoder = null;
    if (plan.settings.encoder === 'worklet') {
      if (!createEncoder) throw new TypeError("PathSet: the plan's encoder is 'worklet' but no encoder node factory was given");
      this.encoder = new WorkletEncoder(ctx, registry, plan.paths, this.degrees, this.buses, createEncoder);
    }
    this.chains = plan.paths.map((path, index) => {
      const chain = new PathChain(ctx, registry, path, {
        maxDelay: plan.maxDelay, degrees: this.degrees, buses: this.buses, createNfc,
        encoder: this.encoder ? { worklet: this.encoder, index } : null,
      });
      const speaker = plan.speakers[path.speakerIndex];
      sources.connect(speaker.bufferIndex, speaker.channel, chain.input);
      return chain;
    });
    this.sh = new Float64Array(plan.channels);
    /** @type {import('../acoustics/types.js').FrameParams|undefined} reused by the engine per tick */
    this.frame = undefined;
    /** @type {import('./rotator.js').Rotator|null} */
    this.rotator = null;
  }

  /** @param {import('./rotator.js').Rotator} rotator */
  connectTo(rotator) {
    this.rotator = rotator;
    this.buses.forEach((bus, c) => { for (const t of rotator.inputTargets(c)) bus.connect(t); });
  }

  /**
   * @param {import('../acoustics/types.js').FrameParams} frame
   * @param {number} time
   * @param {number} duration  ramp length; 0 jumps (for a set that is still silent)
   * @returns {number} paths whose delay is still catching up with a jump (slope limit)
   */
  update(frame, time, duration) {
    const { type, order, sh } = this;
    let pending = 0;
    for (let i = 0; i < this.chains.length; i++) {
      const az = frame.azimuth[i], el = frame.elevation[i];
      // A non-finite direction keeps the chain's last encoder gains rather than throwing mid-walk.
      if (!Number.isFinite(az) || !Number.isFinite(el)) continue;
      shBasis(type, order, az, el, sh);
      if (duration > 0) { if (this.chains[i].update(frame, i, sh, time, duration)) pending++; }
      else this.chains[i].prime(frame, i, sh, time);
    }
    if (this.encoder) this.encoder.commit(time, duration);
    return pending;
  }

  /**
   * Longest delay of the last frame: a fresh delay line outputs silence until it has run that long.
   * @returns {number} s
   */
  maxDelay() {
    let m = 0;
    const d = this.frame?.delay ?? [];
    for (let i = 0; i < d.length; i++) if (d[i] > m) m = d[i];
    return Math.min(m, this.plan.maxDelay);
  }

  /**
   * @param {number} value  0..1
   * @param {number} time
   * @param {number} duration
   */
  fadeTo(value, time, duration) {
    for (const f of this.fades) f.rampTo(value, time, duration);
  }

  /** @returns {Promise<void>} resolves when an encoder worklet has every gain point sent so far */
  sync() { return this.encoder ? this.encoder.sync() : Promise.resolve(); }

  dispose() {
    this.chains.forEach((chain, i) => {
      const speaker = this.plan.speakers[this.plan.paths[i].speakerIndex];
      this.sources.disconnect(speaker.bufferIndex, speaker.channel, chain.input);
      chain.dispose();
    });
    if (this.encoder) this.encoder.dispose();
    this.encoder = null;
    this.registry.releaseAll(this.buses);
    this.chains = [];
    this.buses = [];
  }
}
