// The page's audio: one AudioContext, the engine for the current scene, the HRTF and the decoder
// filters. Every change keeps what is playing until its replacement is ready, then crossfades.
import { WalkEngine } from '../audio/engine.js';
import { loadWorklets } from '../audio/worklets/loadWorklets.js';
import { makeRenderPlan } from '../plan/renderPlan.js';
import { designDecoderAsync } from '../hrtf/designAsync.js';
import { loadHrtfFromBytes } from '../hrtf/loadHrtf.js';
import { unpackHrirSet, isPackedHrir } from '../hrtf/packed.js';
import { LevelMeter } from './levelMeter.js';
import { decodeAudioFile } from '../io/decodeAudio.js';

const SCENE_FADE = 0.08; // s: crossfade between two scenes' engines

/** @typedef {import('./settingsForm.js').UiSettings} UiSettings */

export class AudioSession {
  constructor() {
    /** @type {AudioContext|null} */
    this.ctx = null;
    /** @type {WalkEngine|null} */
    this.engine = null;
    /** @type {import('../hrtf/types.js').HrirSet|null} */
    this.hrirSet = null;
    /** @type {import('../hrtf/types.js').HrirSet['meta']|null} */
    this.hrtfMeta = null;
    /** @type {import('../scene/types.js').Scene|null} */
    this.scene = null;
    /** @type {UiSettings|null} */
    this.settings = null;
    this.volume = 0.7;
    this.playing = false;
    this.error = '';
    /** @type {Map<string, Promise<AudioBuffer>>} decoded files by URL, shared between scenes */
    this.buffers = new Map();
    /** @type {Map<string, Promise<import('../hrtf/types.js').DecoderFilters>>} */
    this.decoders = new Map();
    /** @type {LevelMeter|null} */
    this.meter = null;
    /** @type {UiSettings|null} */
    this.applied = null;
    this.pose = null;
  }

  /** Creates the context on first use; returns null (and says why) when Web Audio is missing. */
  async context() {
    if (this.ctx) return this.ctx;
    const AC = globalThis.AudioContext || /** @type {any} */ (globalThis).webkitAudioContext;
    if (!AC) { this.error = 'this browser has no Web Audio API'; return null; }
    try {
      const ctx = new AC({ latencyHint: 'interactive' });
      await loadWorklets(ctx);
      this.meter = new LevelMeter(ctx);
      this.meter.output.connect(ctx.destination);
      this.ctx = ctx;
      if (ctx.state === 'running') await ctx.suspend(); // silent until the user presses Start
      return ctx;
    } catch (e) {
      this.error = `Web Audio could not start: ${e.message}`;
      return null;
    }
  }

  // ---- HRTF ---------------------------------------------------------------------------------

  /**
   * @param {{label:string, url?:string, file?:File}} which
   * @returns {Promise<{ok:true} | {ok:false, error:string}>}
   */
  async setHrtf(which) {
    let set;
    try {
      const bytes = which.file ? new Uint8Array(await which.file.arrayBuffer()) : await fetchBytes(which.url);
      if (isPackedHrir(bytes)) set = unpackHrirSet(bytes, which.label);
      else {
        const res = await loadHrtfFromBytes(bytes, which.label);
        if (!res.ok) return { ok: false, error: /** @type {any} */ (res).error.message };
        set = res.hrirSet;
      }
    } catch (e) {
      return { ok: false, error: e.message };
    }
    const previous = { set: this.hrirSet, decoders: this.decoders };
    this.hrirSet = set;
    this.decoders = new Map();
    try {
      // Design before switching: a set that cannot be decoded leaves the old one playing.
      const want = this.applied || this.settings;
      const filters = want ? await this.decoderFor(want) : null;
      if (this.engine && filters) this.engine.setDecoder(filters);
    } catch (e) {
      this.hrirSet = previous.set;
      this.decoders = previous.decoders;
      return { ok: false, error: `the decoder could not be designed from this HRTF: ${e.message}` };
    }
    this.hrtfMeta = set.meta;
    return { ok: true };
  }

  /**
   * Decoder filters for these settings and the current HRTF (designed in a worker, cached).
   * @param {UiSettings} s
   * @returns {Promise<import('../hrtf/types.js').DecoderFilters>}
   */
  decoderFor(s) {
    const key = `${s.type}/${s.order}/${s.decoder}/${s.maxRE}`;
    let d = this.decoders.get(key);
    if (!d) {
      d = designDecoderAsync(this.hrirSet, { type: s.type, order: s.order, method: s.decoder, maxRE: s.maxRE });
      d.catch(() => this.decoders.delete(key));
      this.decoders.set(key, d);
    }
    return d;
  }

  // ---- scene and settings -------------------------------------------------------------------

  /**
   * Builds an engine for a new scene; the old one keeps playing until this one is ready.
   * @param {import('../scene/types.js').Scene} scene
   * @param {UiSettings} settings
   */
  async setScene(scene, settings) {
    const ctx = await this.context();
    if (!ctx) {
      // No Web Audio: the scene can still be shown and walked; the status says why it is silent.
      this.scene = scene;
      this.settings = settings;
      return;
    }
    if (!this.hrirSet) throw new Error('no HRTF is loaded');
    const plan = makeRenderPlan(scene, planSettings(settings));
    const buffers = await Promise.all(plan.buffers.map((b) => this.decode(ctx, b.url)));
    const decoder = await this.decoderFor(settings);
    const engine = new WalkEngine(ctx, {
      plan, buffers, decoder, refRadius: this.hrirSet.radius, AudioWorkletNode: globalThis.AudioWorkletNode,
      destination: this.meter.input, volume: 0, pose: this.pose || undefined,
    });
    engine.start(ctx.currentTime);
    engine.setVolume(this.volume);
    const old = this.engine;
    this.engine = engine;
    this.scene = scene;
    this.settings = settings;
    /** what the engine was built with: setSettings compares against it */
    this.applied = settings;
    if (old) {
      old.fadeTime = SCENE_FADE;
      old.setVolume(0);
      setTimeout(() => old.dispose(), SCENE_FADE * 1000 + 150);
    }
    engine.tick();
  }

  /** @param {AudioContext} ctx @param {string} url */
  decode(ctx, url) {
    let p = this.buffers.get(url);
    if (!p) {
      p = fetchBytes(url).then((bytes) => decodeAudioFile(ctx, bytes))
        .catch((e) => { this.buffers.delete(url); throw new Error(`${url}: ${e.message || e}`); });
      this.buffers.set(url, p);
    }
    return p;
  }

  /**
   * Applies new settings to the playing engine, rebuilding only what they change. Rapid changes
   * collapse: a request overtaken by a newer one while its decoder was designed does nothing.
   * @param {UiSettings} s
   */
  async setSettings(s) {
    this.settings = s;
    if (!this.engine || !this.scene) return;
    const engine = this.engine;
    const layoutChanges = (a) => a.type !== s.type || a.order !== s.order;
    const decoder = await this.decoderFor(s);
    if (engine !== this.engine || s !== this.settings) return;
    const had = this.applied;
    const plan = makeRenderPlan(this.scene, planSettings(s));
    if (layoutChanges(had)) engine.setPlan(plan, { decoder });
    else {
      if (s.imageOrder !== had.imageOrder || s.nfc !== had.nfc) engine.setPlan(plan);
      if (s.decoder !== had.decoder || s.maxRE !== had.maxRE) engine.setDecoder(decoder);
    }
    this.applied = s;
    engine.tick();
  }

  // ---- per frame ----------------------------------------------------------------------------

  /**
   * @param {import('../acoustics/types.js').Pose} pose
   * @param {Float64Array|null} headR  R_head from a tracker (already composed with the heading), or null
   */
  setPose(pose, headR) {
    this.pose = pose;
    if (!this.engine) return;
    this.engine.setHeadRotation(headR);
    this.engine.setPose(pose);
  }

  /** Called every animation frame: the engine ramps its parameters when something moved. */
  tick() {
    if (this.engine) this.engine.tick();
  }

  /** @param {number} v linear */
  setVolume(v) {
    this.volume = Math.max(0, Math.min(1, Number.isFinite(v) ? v : 0));
    if (this.engine) this.engine.setVolume(this.volume);
  }

  /** @returns {Promise<boolean>} whether it plays now */
  async toggle() {
    const ctx = await this.context();
    if (!ctx || !this.engine) return false;
    if (this.playing) {
      await this.engine.pause();
      this.playing = false;
    } else {
      if (ctx.state !== 'running') await ctx.resume();
      await this.engine.resume();
      this.playing = true;
    }
    return this.playing;
  }

  status() {
    const ctx = this.ctx;
    const counts = this.engine ? this.engine.nodeCounts() : null;
    /** @type {any} */
    const anyCtx = ctx;
    const stats = anyCtx?.playbackStats;
    return {
      error: this.error,
      state: ctx ? (this.playing ? ctx.state : 'paused') : 'not started',
      sampleRate: ctx?.sampleRate,
      nodes: counts?.total,
      load: anyCtx?.renderCapacity?.averageLoad ?? null,
      underruns: stats && Number.isFinite(stats.underrunEvents) ? stats.underrunEvents : null,
    };
  }

  /** @returns {string[]} the engine's runtime clamps so far (listener on a source, NFC distance, …) */
  notes() { return this.engine ? this.engine.notes.list() : []; }

  /** @returns {{left:number, right:number}} RMS after the decoder, for the test hook */
  levels() {
    // A suspended context's analysers keep showing their last block: silence is the truth then.
    if (!this.meter || !this.playing || this.ctx?.state !== 'running') return { left: 0, right: 0 };
    return this.meter.rms();
  }
}

/** @param {UiSettings} s */
function planSettings(s) {
  return { type: s.type, order: s.order, imageOrder: s.imageOrder, nfc: s.nfc };
}

/** @param {string} url */
async function fetchBytes(url) {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status} for ${url}`);
  return new Uint8Array(await res.arrayBuffer());
}
