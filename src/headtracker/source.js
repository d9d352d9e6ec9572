// One head-tracking control for the UI and the engine: 'none' | 'midi' | 'phone', with the same
// events whichever is active. Each device's raw rotation goes through the pipeline (correction,
// recentre, smoothing); the engine composes the result with the listener's UI heading
// (orientation.js composeWithUi).

import { createPhoneHeadTracker } from './deviceOrientation.js';
import { createEmitter } from './emitter.js';
import { createMidiHeadTracker } from './midi.js';
import { yawPitchRoll } from './orientation.js';
import { createPipeline } from './pipeline.js';
import { identity } from './rotation.js';

/** @typedef {'none'|'midi'|'phone'} SourceKind */

/**
 * @typedef {object} HeadOrientation
 * @property {Float64Array} R   tracker rotation relative to its front (identity for 'none')
 * @property {number} yaw       rad, for display (pitch positive = nose down)
 * @property {number} pitch
 * @property {number} roll
 * @property {SourceKind} source
 * @property {number} time      ms (event time base)
 */
/** @typedef {{source: SourceKind, state: string, input: string|null, message: string}} HeadStatus */
/** @typedef {{source: SourceKind, code: string, message: string, cause: unknown}} HeadError */

/**
 * @typedef {object} HeadSourceOptions
 * @property {import('./midi.js').MidiTrackerOptions} [midi]
 * @property {import('./deviceOrientation.js').PhoneTrackerOptions} [phone]
 * @property {import('./orientation.js').DeviceCorrection} [correction] MrHeadTracker's switches
 * @property {import('./smoothing.js').SmootherOptions | false} [smoothing]
 * @property {{midi?: () => any, phone?: () => any}} [factories] replace the device modules (tests)
 */

const KINDS = ['none', 'midi', 'phone'];

/** @param {HeadSourceOptions} [options] */
export function createHeadSource(options = {}) {
  /** @type {ReturnType<typeof createEmitter<{orientation: HeadOrientation, status: HeadStatus, error: HeadError}>>} */
  const events = createEmitter();
  const makers = {
    midi: options.factories?.midi ?? (() => createMidiHeadTracker(options.midi)),
    phone: options.factories?.phone ?? (() => createPhoneHeadTracker(options.phone)),
  };
  const pipelines = {
    midi: createPipeline({ correction: options.correction, smoothing: options.smoothing }),
    // The phone's heading is a compass bearing: recentre its yaw on the first reading.
    phone: createPipeline({ smoothing: options.smoothing, autoRecentre: 'yaw' }),
  };
  /** @type {{midi?: any, phone?: any}} devices are created on first use, then kept */
  const devices = {};
  /** @type {SourceKind} */
  let active = 'none';

  /** @param {SourceKind} source @param {Float64Array} R @param {number} time */
  function emitOrientation(source, R, time) {
    events.emit('orientation', { R, ...yawPitchRoll(R), source, time });
  }

  /** @param {'midi'|'phone'} kind */
  function device(kind) {
    if (devices[kind]) return devices[kind];
    const d = makers[kind]();
    d.on('orientation', (/** @type {{R: Float64Array, time: number}} */ e) => {
      if (active !== kind) return;
      let R;
      try {
        R = pipelines[kind].process(e.R, e.time);
      } catch (err) {
        events.emit('error', { source: kind, code: 'failed', message: err.message, cause: err });
        return;
      }
      emitOrientation(kind, R, e.time);
    });
    d.on('status', (/** @type {any} */ s) => {
      if (s.state === 'disconnected') pipelines[kind].resetHistory();
      if (active === kind || s.state === 'off') events.emit('status', { source: kind, ...s });
    });
    d.on('error', (/** @type {any} */ e) => events.emit('error', { source: kind, ...e }));
    devices[kind] = d;
    return d;
  }

  return {
    /**
     * Switches the head-tracking source. Call it from the click/tap handler: MIDI and iOS motion
     * access are only granted from a user gesture, so the device's enable() is started before
     * anything else is awaited. Switching to 'none' hands the head back to the UI alone
     * (an identity orientation event).
     * @param {SourceKind} kind
     * @returns {Promise<boolean>} false when the source could not start (an `error` event says why)
     */
    async select(kind) {
      if (!KINDS.includes(kind)) throw new RangeError(`head-tracking source must be 'none', 'midi' or 'phone', got ${JSON.stringify(kind)}`);
      if (kind === active) return true;
      const previous = active;
      active = kind; // first, so the new device's synchronous status events are not filtered out
      const starting = kind === 'none' ? Promise.resolve(true) : device(kind).enable();
      if (previous !== 'none') await devices[previous].disable();
      const ok = await starting;
      if (!ok) {
        if (active === kind) active = 'none';
        emitOrientation('none', identity(), performance.now());
        return false;
      }
      if (kind === 'none') {
        emitOrientation('none', identity(), performance.now());
        events.emit('status', { source: 'none', state: 'off', input: null, message: 'Head tracking off' });
      }
      return true;
    },
    /** @returns {SourceKind} */
    get active() { return active; },
    /**
     * Makes the active device's current orientation straight ahead.
     * @param {'yaw'|'full'} [mode] default 'yaw' (pitch and roll stay absolute)
     */
    recentre(mode = 'yaw') {
      if (active === 'none') return;
      const R = pipelines[active].recentre(mode);
      if (R) emitOrientation(active, R, performance.now());
    },
    /** @param {import('./orientation.js').DeviceCorrection} c applies to the MIDI tracker */
    setCorrection(c) {
      const R = pipelines.midi.setCorrection(c);
      if (R && active === 'midi') emitOrientation('midi', R, performance.now());
    },
    /** @param {import('./smoothing.js').SmootherOptions | false} s */
    setSmoothing(s) { pipelines.midi.setSmoothing(s); pipelines.phone.setSmoothing(s); },
    /** The MIDI tracker (inputs(), select(name), setScheme, setChannel); created on first use. */
    get midi() { return device('midi'); },
    on: events.on,
  };
}
