// The audio engine: a render plan becomes a Web Audio graph
//   sources -> path chains -> encoder buses -> rotator -> binaural decoder -> master -> destination
// driven by a control loop (tick) that turns the listener pose into parameter ramps. Settings can
// change while playing: only the part of the graph that depends on them is rebuilt, old and new
// overlap for one crossfade, and the old part is disposed once silent.
import { NodeRegistry } from './nodeRegistry.js';
import { SourceBank } from './sourceBank.js';
import { PathSet } from './pathSet.js';
import { AmbiChain, SAFETY } from './ambiChain.js';
import { SmoothParam } from './smoothParam.js';
import { nfcFactory } from './nfcNode.js';
import { encoderFactory } from './encoderNode.js';
import { computeFrame } from '../acoustics/frame.js';
import { headRotation } from '../acoustics/pose.js';
import { finitePose } from '../acoustics/poseGuard.js';
import { isRotation } from '../headtracker/rotation.js';
import { ClampNotes } from './clampNotes.js';

/** @typedef {import('../acoustics/types.js').RenderPlan} RenderPlan */
/** @typedef {import('../acoustics/types.js').Pose} Pose */
/** @typedef {import('../hrtf/types.js').DecoderFilters} DecoderFilters */

/**
 * @typedef {object} EngineOptions
 * @property {RenderPlan} plan
 * @property {AudioBuffer[]} buffers   decoded files, parallel to plan.buffers
 * @property {DecoderFilters} decoder  for plan.settings.type/order
 * @property {number} [refRadius]      HRIR measurement radius, m (NFC reference); default 1
 * @property {typeof AudioWorkletNode} [AudioWorkletNode]  the context's class; needed for NFC and the 'worklet' encoder
 * @property {AudioNode} [destination] default ctx.destination
 * @property {number} [volume]         linear master gain, default 1
 * @property {Pose} [pose]             default: the scene's listener start
 * @property {number} [rampTime]       parameter ramps, s (default 0.02)
 * @property {number} [fadeTime]       crossfades, s (default 0.05)
 */

const MAX_RAMP = 0.02;
const MAX_FADE = 0.1;

export class WalkEngine {
  /**
   * @param {BaseAudioContext} ctx
   * @param {EngineOptions} options
   */
  constructor(ctx, options) {
    if (!ctx || typeof ctx.createGain !== 'function') throw new TypeError('WalkEngine: expected an audio context');
    const { plan, buffers, decoder } = options ?? /** @type {EngineOptions} */ ({});
    checkPlan(plan);
    this.ctx = ctx;
    this.rampTime = checkTime('rampTime', options.rampTime ?? MAX_RAMP, MAX_RAMP);
    this.fadeTime = checkTime('fadeTime', options.fadeTime ?? 0.05, MAX_FADE);
    this.volume = checkVolume(options.volume ?? 1);
    this.paused = false;
    this.registry = new NodeRegistry();
    this.refRadius = options.refRadius ?? 1;
    this.createNfc = nfcFactory(ctx, options.AudioWorkletNode ?? globalThis.AudioWorkletNode, this.refRadius);
    this.createEncoder = encoderFactory(ctx, options.AudioWorkletNode ?? globalThis.AudioWorkletNode, { refRadius: this.refRadius });
    /** every runtime clamp, stated (notes.list()) */
    this.notes = new ClampNotes();

    const ls = plan.room.listenerStart;
    const start = { x: ls.x, y: ls.y, z: ls.z, yaw: (plan.room.listenerYaw * Math.PI) / 180, pitch: 0, roll: 0 };
    /** @type {Pose} */
    this.pose = finitePose(options.pose ?? start, finitePose(start, { x: 0, y: 0, z: 1.6, yaw: Math.PI / 2, pitch: 0, roll: 0 }));
    this.rotation = new Float64Array(9);
    /** @type {Float64Array|null} */
    this.headOverride = null;
    this.updateRotation();

    this.sources = new SourceBank(ctx, this.registry, plan.buffers, buffers);
    const master = this.registry.add('output', ctx.createGain());
    this.master = new SmoothParam(master.gain, this.volume, { min: 0 });
    master.connect(options.destination ?? ctx.destination);
    this.masterNode = master;

    this.plan = plan;
    this.ambi = this.makeAmbi(plan, decoder, 1);
    this.paths = this.makePaths(plan, this.ambi, 1, 0);
    /** @type {{at:number, dispose:() => void, paths?:PathSet, ambi?:AmbiChain}[]} parts fading out */
    this.retiring = [];
    this.dirty = false;
    /** keep faded-out parts until dispose() (offline rendering schedules every tick up front) */
    this.deferDisposal = false;
    /** time of the latest tick */
    this.clock = 0;
    /** called when the engine needs ticks again (the page's animation loop listens) */
    this.onActivity = () => {};
  }

  /** @param {number} [when] context time; default now */
  start(when = this.ctx.currentTime) {
    this.sources.start(when);
  }

  /**
   * New listener pose (radians, metres). Non-finite components keep their previous value.
   * @param {Partial<Pose>} pose
   * @returns {boolean} whether the pose changed
   */
  setPose(pose) {
    const next = finitePose(pose, this.pose);
    this.notes.observePose(pose, next, this.now());
    const changed = ['x', 'y', 'z', 'yaw', 'pitch', 'roll'].some((k) => next[k] !== this.pose[k]);
    if (!changed) return false;
    this.pose = next;
    this.updateRotation();
    this.wake();
    return true;
  }

  /**
   * Head orientation as a rotation matrix (a head tracker's quaternion never passes through Euler
   * angles); null returns to the pose's yaw/pitch/roll. Only the rotator follows it: the paths'
   * delays and gains depend on position alone.
   * @param {ArrayLike<number>|null} R  R_head, row-major 3x3, orthonormal
   * @returns {boolean} whether it was accepted (non-finite or non-orthonormal matrices are ignored)
   */
  setHeadRotation(R) {
    if (R == null) {
      if (!this.headOverride) return true;
      this.headOverride = null;
    } else {
      if (!isRotation(R)) return false;
      this.headOverride = Float64Array.from(R);
    }
    this.updateRotation();
    this.wake();
    return true;
  }

  /** @param {number} volume linear, >= 0 */
  setVolume(volume) {
    this.volume = checkVolume(volume);
    if (!this.paused) this.master.rampTo(this.volume, this.now(), this.rampTime);
  }

  /**
   * Fade out, then (on a real-time context) suspend it so the files keep their place.
   * @returns {Promise<void>}
   */
  async pause() {
    if (this.paused) return;
    this.paused = true;
    this.master.rampTo(0, this.now(), this.fadeTime);
    if (isRealtime(this.ctx)) {
      await new Promise((resolve) => setTimeout(resolve, this.fadeTime * 1000 + 20));
      if (this.paused) await /** @type {AudioContext} */ (this.ctx).suspend();
    }
  }

  /** @returns {Promise<void>} */
  async resume() {
    if (!this.paused) return;
    this.paused = false;
    if (isRealtime(this.ctx) && this.ctx.state === 'suspended') await /** @type {AudioContext} */ (this.ctx).resume();
    this.master.rampTo(this.volume, this.now(), this.fadeTime);
  }

  /**
   * Switch to another plan of the same scene (image order, NFC, type, order). Same type and order:
   * only the paths are rebuilt. Otherwise rotator and decoder too, which needs `decoder` filters
   * designed for the new type and order.
   * @param {RenderPlan} plan
   * @param {{decoder?: DecoderFilters}} [options]
   */
  setPlan(plan, { decoder } = {}) {
    checkPlan(plan);
    if (!this.sources.serves(plan.buffers)) {
      throw new RangeError('setPlan: the new plan plays other audio files; build a new engine for another scene');
    }
    const now = this.now();
    const sameLayout = plan.settings.type === this.plan.settings.type && plan.settings.order === this.plan.settings.order;
    // The crossfade starts once the new part carries signal: fresh delay lines are empty for
    // their delay, fresh convolvers for their filter length. Until then the old part plays alone.
    if (sameLayout) {
      const next = this.makePaths(plan, this.ambi, 0, now);
      const start = now + next.maxDelay() + SAFETY;
      next.fadeTo(1, start, this.fadeTime);
      this.paths.fadeTo(0, start, this.fadeTime);
      this.retire(this.paths, null, start + this.fadeTime);
      this.paths = next;
    } else {
      if (!decoder) {
        throw new TypeError(`setPlan: switching to ${plan.settings.type} order ${plan.settings.order} needs decoder filters for it`);
      }
      const ambi = this.makeAmbi(plan, decoder, 0);
      const next = this.makePaths(plan, ambi, 1, now);
      const start = now + next.maxDelay() + ambi.latency + SAFETY;
      ambi.fadeTo(1, start, this.fadeTime);
      const end = this.ambi.fadeTo(0, start, this.fadeTime);
      this.retire(this.paths, this.ambi, end);
      this.ambi = ambi;
      this.paths = next;
    }
    this.plan = plan;
    this.wake();
  }

  /**
   * New HRTF or decoder method for the current type and order: only the convolvers are replaced.
   * @param {DecoderFilters} decoder
   */
  setDecoder(decoder) {
    this.ambi.swapDecoder(decoder, this.now(), this.fadeTime);
    this.wake();
  }

  /**
   * One control-loop step: ramp every parameter to the current pose and dispose faded parts.
   * @param {number} [time] context time the ramps start; default now
   * @returns {boolean} whether the engine wants more ticks (a fade is still running, a delay catching up)
   */
  tick(time = this.ctx.currentTime) {
    if (Number.isFinite(time) && time > this.clock) this.clock = time;
    if (this.dirty) {
      this.dirty = false;
      this.paths.frame = computeFrame(this.paths.plan, this.pose, this.paths.frame);
      const catchingUp = this.paths.update(this.paths.frame, time, this.rampTime);
      this.notes.observeFrame(this.paths.plan, this.paths.frame, time, this.refRadius);
      if (catchingUp > 0) {
        // A delay jump larger than the slope limit is spread over the next ticks.
        this.dirty = true;
        this.notes.add('delay-slope', () => `t = ${time} s: ${catchingUp} path delay(s) jumped faster than the Doppler limit `
          + '(radial speed > 171 m/s, e.g. a teleport); they catch up at slope 0.5 s/s');
      }
      this.ambi.rotate(this.rotation, time, this.rampTime);
      for (const r of this.retiring) {
        if (r.paths) { r.paths.frame = computeFrame(r.paths.plan, this.pose, r.paths.frame); r.paths.update(r.paths.frame, time, this.rampTime); }
        if (r.ambi) r.ambi.rotate(this.rotation, time, this.rampTime);
      }
    }
    if (this.deferDisposal) return false;
    this.retiring = this.retiring.filter((r) => {
      if (r.at > time) return true;
      r.dispose();
      return false;
    });
    const decoderFading = this.ambi.collect(time);
    return this.retiring.length > 0 || decoderFading || this.dirty;
  }

  /**
   * Waits until every encoder worklet has received the gains scheduled so far. Port messages are
   * asynchronous: an offline render that starts first would play its opening with stale gains.
   * @returns {Promise<void>}
   */
  async sync() {
    const sets = [this.paths, ...this.retiring.map((r) => r.paths).filter(Boolean)];
    await Promise.all(sets.map((p) => p.sync()));
  }

  /** @returns {Record<string, number>} live nodes by kind, plus `total` */
  nodeCounts() {
    const counts = this.registry.counts();
    counts.total = this.registry.size;
    return counts;
  }

  /**
   * Feed the head-relative Ambisonics stream (rotator buses) to merger inputs first.. (for HOA
   * recording); follows the current type and order only.
   * @param {AudioNode} merger
   * @param {number} first
   */
  connectAmbisonicsTap(merger, first) {
    this.ambi.connectTap(merger, first);
  }

  dispose() {
    for (const r of this.retiring) r.dispose();
    this.retiring = [];
    this.paths.dispose();
    this.ambi.dispose();
    this.sources.dispose();
    this.registry.release(this.masterNode);
  }

  // --- internals ---

  /** Context time changes start at: the last tick's time when ticks run ahead (offline). */
  now() {
    return Math.max(this.ctx.currentTime, this.clock);
  }

  wake() {
    this.dirty = true;
    this.onActivity();
  }

  updateRotation() {
    const R = this.headOverride || headRotation(this.pose);
    // The field turns opposite to the head: R_head transposed.
    for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) this.rotation[i * 3 + j] = R[j * 3 + i];
  }

  /**
   * @param {RenderPlan} plan
   * @param {DecoderFilters} decoder
   * @param {number} gain
   */
  makeAmbi(plan, decoder, gain) {
    const { type, order } = plan.settings;
    return new AmbiChain(this.ctx, this.registry, { type, order, channels: plan.channels }, decoder, this.rotation, this.masterNode, gain);
  }

  /**
   * A path set primed (jumped, not ramped: it is silent) to the current pose.
   * @param {RenderPlan} plan
   * @param {AmbiChain} ambi
   * @param {number} gain  initial bus gain
   * @param {number} time
   */
  makePaths(plan, ambi, gain, time) {
    const set = new PathSet(this.ctx, this.registry, plan, this.sources, {
      initialGain: gain, createNfc: this.createNfc, createEncoder: this.createEncoder,
    });
    set.connectTo(ambi.rotator);
    set.frame = computeFrame(plan, this.pose);
    set.update(set.frame, time, 0);
    this.notes.observeFrame(plan, set.frame, time, this.refRadius);
    return set;
  }

  /**
   * @param {PathSet} paths
   * @param {AmbiChain|null} ambi
   * @param {number} at
   */
  retire(paths, ambi, at) {
    this.retiring.push({
      at,
      paths,
      ambi: ambi ?? undefined,
      dispose: () => { paths.dispose(); if (ambi) ambi.dispose(); },
    });
  }
}

/** @param {BaseAudioContext} ctx */
function isRealtime(ctx) {
  return typeof (/** @type {any} */ (ctx).startRendering) !== 'function';
}

/** @param {RenderPlan} plan */
function checkPlan(plan) {
  if (!plan || !plan.settings || !Array.isArray(plan.paths) || !Array.isArray(plan.buffers) || !plan.room) {
    throw new TypeError('WalkEngine: expected a RenderPlan from makeRenderPlan(scene, settings)');
  }
  if (!(plan.maxDelay > 0)) throw new RangeError(`WalkEngine: plan.maxDelay must be positive, got ${plan.maxDelay}`);
}

/** @param {number} v */
function checkVolume(v) {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < 0) {
    throw new RangeError(`volume must be a finite number >= 0, got ${String(v)}`);
  }
  return v;
}

/**
 * @param {string} name
 * @param {number} v
 * @param {number} max
 */
function checkTime(name, v, max) {
  if (typeof v !== 'number' || !(v > 0) || v > max) throw new RangeError(`${name} must be in (0, ${max}] s, got ${String(v)}`);
  return v;
}

