// The signal chain of one propagation path (direct sound or image source):
// delay (eq. 7, Doppler from its ramps) -> gain (eqs. 5, 6) -> reflection low-pass -> NFC node ->
// one encoder gain per Ambisonics channel, summed on the encoder buses ('nodes' encoder), or
// -> one lane of the path set's encoder worklet, which also runs the NFC filters ('worklet'
// encoder, src/audio/encoderWorklet.js).
import { SmoothParam } from './smoothParam.js';

// Web Audio's biquad Q for low-pass is in dB: -3.01 dB is Q = 1/sqrt(2), Butterworth, so the
// wall absorption never adds a resonant bump at the cut-off.
const BUTTERWORTH_Q_DB = 20 * Math.log10(Math.SQRT1_2);

// A delay d(t) reads the input at t − d(t): the read point moves forward only while d' < 1, and
// the pitch factor is 1 − d'. Radial speeds up to 0.5·343 = 171 m/s are rendered exactly; a faster
// move or a teleport lets the delay catch up at this slope (an octave down or a fifth up) instead
// of playing the input backwards or skipping it.
export const MAX_DELAY_SLOPE = 0.5;

export class PathChain {
  /**
   * @param {BaseAudioContext} ctx
   * @param {import('./nodeRegistry.js').NodeRegistry} registry
   * @param {import('../acoustics/types.js').PathPlan} path
   * @param {{maxDelay:number, degrees:ArrayLike<number>, buses:AudioNode[],
   *   createNfc?: ((maxDegree:number) => AudioWorkletNode)|null,
   *   encoder?: {worklet: import('./encoderWorklet.js').WorkletEncoder, index: number}|null}} options
   *   degrees: degree of each channel; createNfc: needed only when path.nfc without encoder; encoder: the path
   *   set's encoder worklet and this path's index in it (no encoder GainNodes are built then)
   */
  constructor(ctx, registry, path, { maxDelay, degrees, buses, createNfc = null, encoder = null }) {
    this.registry = registry;
    this.path = path;
    this.degrees = degrees;
    this.maxDelay = maxDelay;
    /** @type {AudioNode[]} */
    this.nodes = [];
    const add = (kind, node) => { this.nodes.push(registry.add(kind, node)); return node; };

    const delay = add('delays', ctx.createDelay(maxDelay));
    this.input = delay;
    this.delay = new SmoothParam(delay.delayTime, 0, { min: 0, max: maxDelay, maxRate: MAX_DELAY_SLOPE });
    const gain = add('pathGains', ctx.createGain());
    this.gain = new SmoothParam(gain.gain, 0);
    delay.connect(gain);
    /** @type {AudioNode} */
    let last = gain;
    if (path.order > 0 && path.lowpassHz != null) {
      const lowpass = add('lowpasses', ctx.createBiquadFilter());
      lowpass.type = 'lowpass';
      // Static per path: set once, before anything is heard.
      new SmoothParam(lowpass.frequency, path.lowpassHz, { min: 10, max: ctx.sampleRate / 2 });
      new SmoothParam(lowpass.Q, BUTTERWORTH_Q_DB);
      last.connect(lowpass);
      last = lowpass;
    }
    /** @type {SmoothParam|null} */
    this.nfcDistance = null;
    let nfc = null;
    // With the worklet encoder the NFC filters run inside it: no node here.
    if (path.nfc && !encoder) {
      if (!createNfc) throw new Error(`PathChain: path ${path.id} asks for NFC but no NFC node factory was given`);
      const maxDegree = Math.max(0, ...Array.from(degrees));
      nfc = add('nfc', createNfc(maxDegree));
      this.nfcDistance = new SmoothParam(nfc.parameters.get('distance'), 1, { min: 1e-3 });
      last.connect(nfc);
    }
    /** @type {SmoothParam[]} */
    this.encoders = [];
    this.worklet = encoder;
    if (encoder) {
      encoder.worklet.connectPath(encoder.index, last);
      return;
    }
    for (let c = 0; c < degrees.length; c++) {
      const enc = add('encoderGains', ctx.createGain());
      this.encoders.push(new SmoothParam(enc.gain, 0));
      if (nfc) nfc.connect(enc, degrees[c], 0);
      else last.connect(enc);
      enc.connect(buses[c]);
    }
  }

  /**
   * Ramp this path to one frame's numbers.
   * @param {import('../acoustics/types.js').FrameParams} frame
   * @param {number} i          this path's index in the frame
   * @param {ArrayLike<number>} sh  basis functions at the path's direction, one per channel
   * @param {number} time       s
   * @param {number} duration   ramp length, s
   * @returns {boolean} the delay is still catching up (slope limit): tick again
   */
  update(frame, i, sh, time, duration) {
    this.apply(frame, i, sh, (p, v) => p.rampTo(v, time, duration));
    return this.delay.pending;
  }

  /**
   * Jump straight to one frame's numbers: for a chain that is still silent (its set fades in),
   * where a ramp from zero delay would be heard as a Doppler chirp.
   * @param {import('../acoustics/types.js').FrameParams} frame
   * @param {number} i
   * @param {ArrayLike<number>} sh
   * @param {number} time
   */
  prime(frame, i, sh, time) {
    this.apply(frame, i, sh, (p, v) => p.jumpTo(v, time));
  }

  /**
   * @param {import('../acoustics/types.js').FrameParams} frame
   * @param {number} i
   * @param {ArrayLike<number>} sh
   * @param {(p:SmoothParam, v:number) => boolean} set
   */
  apply(frame, i, sh, set) {
    set(this.delay, frame.delay[i]);
    set(this.gain, frame.gain[i]);
    if (this.nfcDistance) set(this.nfcDistance, frame.nfcDistance[i]);
    const near = frame.nearField[i];
    // The worklet's gains are staged here and sent for the whole set at once (PathSet.update).
    if (this.worklet) this.worklet.worklet.writePath(this.worklet.index, sh, near, frame.nfcDistance[i]);
    for (let c = 0; c < this.encoders.length; c++) {
      set(this.encoders[c], this.degrees[c] > 0 ? sh[c] * near : sh[c]);
    }
  }

  /** Disconnects and forgets every node; the feeding source is disconnected by the owner. */
  dispose() {
    this.registry.releaseAll(this.nodes);
    this.nodes = [];
  }
}
