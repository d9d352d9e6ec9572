import { describe, it, expect, afterEach } from 'vitest';
import { WebMidi } from 'webmidi';
import { createHeadSource } from '../../src/headtracker/source.js';
import { createMidiHeadTracker } from '../../src/headtracker/midi.js';
import { MIDI_DENIED, MIDI_NO_BACKEND } from '../../src/headtracker/midiErrors.js';
import { createFakeMidi, settle } from '../headtracker/fakeMidi.js';
import { azimuthDeg, mtv, mv, pair } from '../headtracker/reference.js';

afterEach(async () => {
  if (WebMidi.enabled) await WebMidi.disable();
});

describe('head tracking in Chromium', () => {
  it('WEBMIDI.js with a fake MIDIAccess: golden yaw, hot-plug', async () => {
    const fake = createFakeMidi({ inputs: ['MrHeadTracker'] });
    const t = createMidiHeadTracker({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction, scheme: 'ypr' });
    const seen = [];
    const states = [];
    t.on('orientation', (e) => seen.push(e));
    t.on('status', (s) => states.push(s.state));
    expect(await t.enable()).toBe(true);
    for (const [cc, v] of pair(0, 12288)) fake.controlChange('MrHeadTracker', 1, cc, v);
    expect(seen).toHaveLength(1);
    // Head turned left by 90°: a world source straight ahead is heard at −90° (right).
    expect(azimuthDeg(mtv(seen[0].R, [1, 0, 0]))).toBeCloseTo(-90, 10);
    fake.unplug('MrHeadTracker');
    await settle();
    fake.plug('MrHeadTracker');
    await settle();
    expect(states.slice(-2)).toEqual(['disconnected', 'connected']);
    for (const [cc, v] of pair(0, 4096)) fake.controlChange('MrHeadTracker', 1, cc, v);
    expect(azimuthDeg(mv(seen.at(-1).R, [1, 0, 0]))).toBeCloseTo(-90, 10);
    await t.disable();
  });

  it("the phone source reads the browser's own DeviceOrientationEvent", async () => {
    expect(typeof DeviceOrientationEvent).toBe('function');
    const src = createHeadSource({ smoothing: false });
    const seen = [];
    src.on('orientation', (e) => seen.push(e));
    expect(await src.select('phone')).toBe(true);
    window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: 10, beta: 90, gamma: 0 }));
    window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: 40, beta: 90, gamma: 0 }));
    expect(seen.at(-1).source).toBe('phone');
    expect(seen.at(-1).yaw * 180 / Math.PI).toBeCloseTo(30, 9);
    await src.select('none');
  });

  it('the real Web MIDI API fails here with a clear message, not a crash', async () => {
    // Headless Chromium under Playwright denies the MIDI permission (NotAllowedError, measured);
    // granted, it would find no backend (InvalidStateError, design.md §3). Either is a sentence.
    const t = createMidiHeadTracker();
    const errors = [];
    t.on('error', (e) => errors.push(e));
    expect(await t.enable()).toBe(false);
    expect(errors).toHaveLength(1);
    const expected = { denied: MIDI_DENIED, 'no-backend': MIDI_NO_BACKEND };
    expect(Object.keys(expected)).toContain(errors[0].code);
    expect(errors[0].message).toBe(expected[errors[0].code]);
  });
});
