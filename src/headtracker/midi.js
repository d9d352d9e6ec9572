// MrHeadTracker over Web MIDI through WEBMIDI.js 3.3.1.
// Traps (design.md §3): per-controller events never fire on an Input and fire twice on a channel,
// so we listen to the plain `controlchange` event; WEBMIDI.js does not pair 14-bit values, the
// decoder does. Hot-plug comes from WebMidi's `connected`/`disconnected` events.

import { WebMidi } from 'webmidi';
import { createDecoder } from './decoder.js';
import { createEmitter } from './emitter.js';
import { describeMidiFailure } from './midiErrors.js';

/** @typedef {'off'|'waiting'|'connected'|'disconnected'} MidiState */
/** @typedef {{R: Float64Array, time: number}} RawOrientation R_head as the device sends it */
/** @typedef {{state: MidiState, input: string|null, message: string}} MidiStatus */

/**
 * @typedef {object} MidiTrackerOptions
 * @property {(o: {sysex?: boolean, software?: boolean}) => Promise<any>} [requestMIDIAccessFunction]
 *   a MIDIAccess provider (tests inject a fake); default navigator.requestMIDIAccess
 * @property {import('./decoder.js').SchemeSetting} [scheme] default 'auto'
 * @property {number|'all'} [channel] default 1
 * @property {RegExp} [preferred] input names pre-selected, default /head ?tracker/i
 * @property {{requestMIDIAccess?: Function}} [navigator] only to test the "no Web MIDI" path
 */

/** @param {MidiTrackerOptions} [options] */
export function createMidiHeadTracker(options = {}) {
  const decoder = createDecoder({ scheme: options.scheme, channel: options.channel });
  const preferred = options.preferred ?? /head ?tracker/i;
  /** @type {ReturnType<typeof createEmitter<{orientation: RawOrientation, status: MidiStatus, error: import('./midiErrors.js').MidiFailure}>>} */
  const events = createEmitter();
  /** @type {any} the WEBMIDI.js Input we listen to */
  let bound = null;
  /** @type {string|null} */
  let selectedName = null;
  /** @type {MidiState} */
  let state = 'off';
  let enabled = false;

  /** @param {MidiState} s @param {string} message */
  function setStatus(s, message) {
    state = s;
    events.emit('status', { state: s, input: selectedName, message });
  }

  /** @param {any} e a WEBMIDI.js controlchange event */
  function onControlChange(e) {
    let R;
    try {
      R = decoder.feed(e.message.channel, e.controller.number, e.rawValue);
    } catch (err) {
      events.emit('error', { code: 'failed', message: `Ignored a malformed MIDI message: ${err.message}`, cause: err });
      return;
    }
    if (R) events.emit('orientation', { R, time: e.timestamp ?? performance.now() });
  }

  function unbind() {
    if (!bound) return;
    try {
      bound.removeListener('controlchange', onControlChange);
    } catch {
      // A destroyed Input (WebMidi disabled) has no channels left to remove from: nothing to undo.
    }
    bound = null;
  }

  /** @param {any} input */
  function bind(input) {
    if (bound === input) return;
    unbind();
    bound = input;
    decoder.resetPending();
    input.addListener('controlchange', onControlChange);
  }

  /** @param {string} name @returns {any} */
  function findInput(name) {
    return WebMidi.inputs.find((i) => i.name === name) ?? null;
  }

  /** @param {any} e */
  function onConnected(e) {
    const port = e.port;
    if (!port || port.type !== 'input') return;
    if (selectedName === null && preferred.test(port.name)) selectedName = port.name;
    if (port.name !== selectedName) return;
    const input = findInput(selectedName);
    if (!input) return;
    const wasDisconnected = state === 'disconnected';
    bind(input);
    if (state !== 'connected') {
      setStatus('connected', wasDisconnected
        ? `Head tracker "${selectedName}" is back: head tracking resumed`
        : `Head tracker "${selectedName}" connected`);
    }
  }

  /** @param {any} e */
  function onDisconnected(e) {
    const port = e.port;
    if (!port || port.type !== 'input' || port.name !== selectedName) return;
    unbind();
    decoder.resetPending();
    setStatus('disconnected', `Head tracker "${selectedName}" was unplugged: the head orientation is frozen; plug it back in to resume`);
  }

  function waitingMessage() {
    return WebMidi.inputs.length === 0
      ? 'No MIDI input found: plug in the head tracker (it is picked up automatically)'
      : 'No head tracker among the MIDI inputs: choose one';
  }

  return {
    /**
     * Asks for MIDI access; call it from a user gesture (a click), as browsers prompt for it.
     * Resolves true when MIDI is running (with or without a tracker plugged in), false after an
     * `error` event explained why not.
     * @returns {Promise<boolean>}
     */
    async enable() {
      if (enabled) return true;
      const nav = options.navigator ?? globalThis.navigator;
      if (!options.requestMIDIAccessFunction && typeof nav?.requestMIDIAccess !== 'function') {
        // Checked here, not left to WEBMIDI.js: under Node it would try to load a native backend.
        events.emit('error', describeMidiFailure(new TypeError('navigator.requestMIDIAccess is not a function')));
        return false;
      }
      try {
        await WebMidi.enable({ sysex: false, requestMIDIAccessFunction: options.requestMIDIAccessFunction });
      } catch (err) {
        events.emit('error', describeMidiFailure(err));
        return false;
      }
      enabled = true;
      WebMidi.addListener('connected', onConnected);
      WebMidi.addListener('disconnected', onDisconnected);
      const names = WebMidi.inputs.map((i) => i.name);
      if (selectedName === null || !names.includes(selectedName)) {
        selectedName = names.find((n) => preferred.test(n)) ?? null;
      }
      const input = selectedName === null ? null : findInput(selectedName);
      if (input) {
        bind(input);
        setStatus('connected', `Head tracker "${selectedName}" connected`);
      } else {
        setStatus('waiting', waitingMessage());
      }
      return true;
    },

    /** Stops listening and releases MIDI (WebMidi.disable), so enable() can run again. */
    async disable() {
      if (!enabled) return;
      enabled = false;
      unbind();
      WebMidi.removeListener('connected', onConnected);
      WebMidi.removeListener('disconnected', onDisconnected);
      await WebMidi.disable();
      setStatus('off', 'Head tracker off');
    },

    /** @returns {string[]} names of the MIDI inputs present now */
    inputs() {
      return enabled ? WebMidi.inputs.map((i) => i.name) : [];
    },

    /** @returns {string|null} */
    get selected() { return selectedName; },
    /** @returns {MidiState} */
    get state() { return state; },
    /** @returns {import('./decoder.js').Scheme} */
    get scheme() { return decoder.scheme; },

    /**
     * Listen to another input by name.
     * @param {string} name
     * @returns {boolean} false (with an `error` event) when no such input exists
     */
    select(name) {
      const input = enabled ? findInput(name) : null;
      if (!input) {
        events.emit('error', { code: 'failed', message: `No MIDI input named "${name}"${enabled ? '' : ' (MIDI is not enabled yet)'}`, cause: null });
        return false;
      }
      selectedName = name;
      bind(input);
      setStatus('connected', `Head tracker "${name}" connected`);
      return true;
    },

    /** @param {import('./decoder.js').SchemeSetting} s */
    setScheme(s) { decoder.setScheme(s); },
    /** @param {number|'all'} c */
    setChannel(c) { decoder.setChannel(c); },
    on: events.on,
  };
}
