// What a listener sees when MIDI fails: the DOMException names browsers throw from
// requestMIDIAccess (design.md §3), turned into a sentence that says what to do.

/** @typedef {{code:'unsupported'|'denied'|'no-backend'|'failed', message:string, cause:unknown}} MidiFailure */

export const MIDI_UNSUPPORTED = 'Web MIDI is not available in this browser (use Chrome or Edge) or the page is not served over https/localhost';
export const MIDI_DENIED = "MIDI access was denied: allow MIDI devices for this site in the browser's site settings, then enable the head tracker again";
export const MIDI_NO_BACKEND = 'MIDI could not start: this browser has no MIDI backend on this system (no MIDI service or driver; headless browsers have none)';

/**
 * @param {unknown} err what requestMIDIAccess (or WebMidi.enable) rejected with
 * @returns {MidiFailure}
 */
export function describeMidiFailure(err) {
  const name = err && typeof err === 'object' && 'name' in err ? String(err.name) : '';
  if (err instanceof TypeError || name === 'TypeError') return { code: 'unsupported', message: MIDI_UNSUPPORTED, cause: err };
  if (name === 'NotAllowedError' || name === 'SecurityError') return { code: 'denied', message: MIDI_DENIED, cause: err };
  if (name === 'InvalidStateError') return { code: 'no-backend', message: MIDI_NO_BACKEND, cause: err };
  const detail = err && typeof err === 'object' && 'message' in err ? String(err.message) : String(err);
  return { code: 'failed', message: `MIDI could not start: ${detail || 'unknown error'}`, cause: err };
}
