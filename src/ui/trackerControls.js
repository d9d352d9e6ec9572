// Wires the head-tracker controls to the head-tracking source and the app's head orientation.
import { createHeadSource } from '../headtracker/source.js';

/** @param {any} app the App */
export function bindHeadTracker(app) {
  const $ = app.$;
  const select = $('tracker-select');
  const inputSel = $('midi-input');
  const info = $('tracker-info');
  const flags = { invert: $('invert-check'), flipYaw: $('flip-yaw'), flipPitch: $('flip-pitch'), flipRoll: $('flip-roll') };
  const source = createHeadSource();
  app.headSource = source;

  const say = (text) => { info.textContent = text; };
  const fillInputs = () => {
    const names = source.midi.inputs();
    const current = inputSel.value;
    inputSel.replaceChildren(...names.map((n) => new Option(n, n)));
    if (names.includes(current)) inputSel.value = current;
  };

  source.on('orientation', (e) => {
    // Identity from 'none' hands the head back to the sliders alone.
    app.trackerR = e.source === 'none' ? null : e.R;
    app.dirty = true;
  });
  source.on('status', (s) => {
    const yawOnly = app.settings.type === '3D' ? '' : ' (2D and mixed use yaw only)';
    say(`${s.message}${s.state === 'connected' ? yawOnly : ''}`);
    if (s.source === 'midi') fillInputs();
  });
  source.on('error', (e) => say(e.message));

  select.addEventListener('change', async () => {
    // select() must start inside the user gesture: MIDI and iOS motion permissions need it.
    const ok = await source.select(select.value);
    if (!ok) select.value = 'none';
    if (select.value === 'midi') fillInputs();
  });
  inputSel.addEventListener('change', () => source.midi.select(inputSel.value));
  // Auto-detection needs CC 19/51; a quaternion tracker joined mid-stream may only send w, x, y.
  $('midi-scheme').addEventListener('change', (e) => source.midi.setScheme(e.target.value));
  $('recentre-button').addEventListener('click', () => source.recentre('yaw'));
  const correction = () => Object.fromEntries(Object.entries(flags).map(([k, el]) => [k, el.checked]));
  for (const el of Object.values(flags)) el.addEventListener('change', () => source.setCorrection(correction()));
}
