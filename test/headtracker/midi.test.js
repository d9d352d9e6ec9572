import { describe, it, expect, afterEach } from 'vitest';
import { WebMidi } from 'webmidi';
import { createMidiHeadTracker } from '../../src/headtracker/midi.js';
import { MIDI_DENIED, MIDI_NO_BACKEND, MIDI_UNSUPPORTED } from '../../src/headtracker/midiErrors.js';
import { createFakeMidi, settle } from './fakeMidi.js';
import { azimuthDeg, mv, pair } from './reference.js';

/** Collects a tracker's events by type. */
function record(tracker) {
  const log = { orientation: [], status: [], error: [] };
  for (const type of Object.keys(log)) tracker.on(type, (e) => log[type].push(e));
  return log;
}

/** Sends component i's 14-bit value as the firmware does, LSB then MSB. */
function send(fake, name, i, v, channel = 1) {
  for (const [cc, val] of pair(i, v)) fake.controlChange(name, channel, cc, val);
}

const trackers = [];
/** YPR by default: these tests are about the MIDI plumbing; detection has its own test. */
function make(options) {
  const t = createMidiHeadTracker({ scheme: 'ypr', ...options });
  trackers.push(t);
  return t;
}

afterEach(async () => {
  for (const t of trackers.splice(0)) await t.disable();
  if (WebMidi.enabled) await WebMidi.disable();
});

describe('MIDI head tracker over WEBMIDI.js with a fake MIDIAccess', () => {
  it('lists the inputs and pre-selects the head tracker', async () => {
    const fake = createFakeMidi({ inputs: ['USB Keyboard', 'MrHeadTracker'], outputs: ['Synth'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    expect(await t.enable()).toBe(true);
    expect(t.inputs()).toEqual(['USB Keyboard', 'MrHeadTracker']);
    expect(t.selected).toBe('MrHeadTracker');
    expect(log.status.at(-1)).toMatchObject({ state: 'connected', input: 'MrHeadTracker' });
  });

  it('emits one orientation per committed component, with the golden +90° yaw', async () => {
    const fake = createFakeMidi({ inputs: ['Mr Head Tracker'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    await t.enable();
    fake.controlChange('Mr Head Tracker', 1, 48, 0);
    expect(log.orientation).toHaveLength(0); // LSB alone
    fake.controlChange('Mr Head Tracker', 1, 16, 96);
    // Exactly one: the plain controlchange listener does not double up like channel events do.
    expect(log.orientation).toHaveLength(1);
    expect(azimuthDeg(mv(log.orientation[0].R, [1, 0, 0]))).toBeCloseTo(90, 10);
    expect(Number.isFinite(log.orientation[0].time)).toBe(true);
  });

  it('ignores messages on other channels and from other inputs', async () => {
    const fake = createFakeMidi({ inputs: ['MrHeadTracker', 'Keyboard'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    await t.enable();
    send(fake, 'MrHeadTracker', 0, 12288, 2);
    send(fake, 'Keyboard', 0, 12288, 1);
    expect(log.orientation).toHaveLength(0);
    send(fake, 'MrHeadTracker', 0, 12288, 1);
    expect(log.orientation).toHaveLength(1);
  });

  it('switches input by name and reports an unknown name clearly', async () => {
    const fake = createFakeMidi({ inputs: ['MrHeadTracker', 'Other tracker'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    await t.enable();
    expect(t.select('Other tracker')).toBe(true);
    send(fake, 'MrHeadTracker', 0, 12288);
    expect(log.orientation).toHaveLength(0);
    send(fake, 'Other tracker', 0, 4096);
    expect(azimuthDeg(mv(log.orientation[0].R, [1, 0, 0]))).toBeCloseTo(-90, 10);
    expect(t.select('Nope')).toBe(false);
    expect(log.error.at(-1).message).toBe('No MIDI input named "Nope"');
  });

  it('detects quaternion data and can be forced to YPR', async () => {
    const fake = createFakeMidi({ inputs: ['MrHeadTracker'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction, scheme: 'auto' });
    await t.enable();
    expect(t.scheme).toBe('ypr');
    send(fake, 'MrHeadTracker', 3, 8191);
    expect(t.scheme).toBe('quaternion');
    t.setScheme('ypr');
    expect(t.scheme).toBe('ypr');
  });

  it('freezes and says so when the tracker is unplugged, and resumes when it is back', async () => {
    const fake = createFakeMidi({ inputs: ['MrHeadTracker'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    await t.enable();
    await settle();
    send(fake, 'MrHeadTracker', 0, 12288);
    expect(log.orientation).toHaveLength(1);

    fake.controlChange('MrHeadTracker', 1, 48, 77); // half a pair, then the cable goes
    fake.unplug('MrHeadTracker');
    await settle();
    expect(t.state).toBe('disconnected');
    expect(log.status.at(-1).message).toMatch(/unplugged: the head orientation is frozen/);
    expect(t.inputs()).toEqual([]);

    fake.plug('MrHeadTracker');
    await settle();
    expect(t.state).toBe('connected');
    expect(log.status.at(-1).message).toMatch(/back: head tracking resumed/);
    // The stale LSB 77 from before the unplug was dropped: MSB 32 alone commits 4096 → −90°.
    fake.controlChange('MrHeadTracker', 1, 16, 32);
    expect(log.orientation).toHaveLength(2);
    expect(azimuthDeg(mv(log.orientation[1].R, [1, 0, 0]))).toBeCloseTo(-90, 10);
  });

  it('waits for a tracker and picks it up when plugged in', async () => {
    const fake = createFakeMidi({ inputs: ['Keyboard'] });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    await t.enable();
    expect(t.state).toBe('waiting');
    expect(log.status.at(-1).message).toMatch(/No head tracker among the MIDI inputs/);
    fake.plug('MrHeadTracker');
    await settle();
    await settle();
    expect(t.selected).toBe('MrHeadTracker');
    expect(t.state).toBe('connected');
    send(fake, 'MrHeadTracker', 0, 8192);
    expect(log.orientation).toHaveLength(1);
  });

  it('can be disabled and enabled again with another MIDI access', async () => {
    const first = createFakeMidi({ inputs: ['MrHeadTracker'] });
    const t = make({ requestMIDIAccessFunction: first.requestMIDIAccessFunction });
    await t.enable();
    await t.disable();
    expect(WebMidi.enabled).toBe(false);
    expect(t.state).toBe('off');
    expect(t.inputs()).toEqual([]);

    const second = createFakeMidi({ inputs: ['Head Tracker 2'] });
    const t2 = make({ requestMIDIAccessFunction: second.requestMIDIAccessFunction });
    const log = record(t2);
    expect(await t2.enable()).toBe(true);
    expect(t2.inputs()).toEqual(['Head Tracker 2']);
    send(second, 'Head Tracker 2', 0, 12288);
    expect(log.orientation).toHaveLength(1);
    expect(second.requests).toBe(1);
  });
});

describe('MIDI failures become clear messages', () => {
  const cases = [
    ['NotAllowedError', 'denied', MIDI_DENIED],
    ['SecurityError', 'denied', MIDI_DENIED],
    ['InvalidStateError', 'no-backend', MIDI_NO_BACKEND],
    [new TypeError('navigator.requestMIDIAccess is not a function'), 'unsupported', MIDI_UNSUPPORTED],
  ];
  for (const [failWith, code, message] of cases) {
    it(`${failWith instanceof Error ? 'TypeError' : failWith} → ${code}`, async () => {
      const fake = createFakeMidi({ failWith });
      const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
      const log = record(t);
      expect(await t.enable()).toBe(false);
      expect(log.error).toHaveLength(1);
      expect(log.error[0]).toMatchObject({ code, message });
      expect(WebMidi.enabled).toBe(false);
    });
  }

  it('no Web MIDI API at all → the browser/https message', async () => {
    const t = make({ navigator: {} });
    const log = record(t);
    expect(await t.enable()).toBe(false);
    expect(log.error[0].message).toBe(MIDI_UNSUPPORTED);
  });

  it('an unknown failure keeps its own text', async () => {
    const fake = createFakeMidi({ failWith: new Error('driver exploded') });
    const t = make({ requestMIDIAccessFunction: fake.requestMIDIAccessFunction });
    const log = record(t);
    await t.enable();
    expect(log.error[0]).toMatchObject({ code: 'failed', message: 'MIDI could not start: driver exploded' });
  });
});
