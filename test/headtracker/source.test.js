import { describe, it, expect, afterEach } from 'vitest';
import { WebMidi } from 'webmidi';
import { createHeadSource } from '../../src/headtracker/source.js';
import { composeWithUi } from '../../src/headtracker/orientation.js';
import { createFakeMidi, settle } from './fakeMidi.js';
import { DEG, azimuthDeg, mtv, mv, pair, rotationDistance } from './reference.js';

class OrientationEvent extends Event {
  constructor(alpha, beta, gamma) {
    super('deviceorientation');
    Object.assign(this, { alpha, beta, gamma });
  }
}

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

function record(src) {
  const log = { orientation: [], status: [], error: [] };
  for (const k of Object.keys(log)) src.on(k, (e) => log[k].push(e));
  return log;
}

const sources = [];
afterEach(async () => {
  for (const s of sources.splice(0)) await s.select('none');
  if (WebMidi.enabled) await WebMidi.disable();
});

function make(extra = {}) {
  const fake = createFakeMidi({ inputs: ['MrHeadTracker'] });
  const target = new EventTarget();
  const src = createHeadSource({
    midi: { requestMIDIAccessFunction: fake.requestMIDIAccessFunction, scheme: 'ypr' },
    phone: { target, DeviceOrientationEvent: OrientationEvent },
    smoothing: false,
    ...extra,
  });
  sources.push(src);
  return { src, fake, target, log: record(src) };
}

describe('head-tracking source selector', () => {
  it("'midi' delivers the tracker through the corrections, with angles for display", async () => {
    const { src, fake, log } = make({ correction: { invert: true } });
    expect(await src.select('midi')).toBe(true);
    // An inverted tracker sends yaw −30° for a head turned 30° to the left.
    const v = Math.floor(((-30 + 180) * 16384) / 360);
    for (const [cc, val] of pair(0, v)) fake.controlChange('MrHeadTracker', 1, cc, val);
    const e = log.orientation.at(-1);
    expect(e.source).toBe('midi');
    const sent = v * 360 / 16384 - 180;
    expect(e.yaw / DEG).toBeCloseTo(-sent, 9);
    expect(azimuthDeg(mv(e.R, [1, 0, 0]))).toBeCloseTo(-sent, 9);
  });

  it('the engine composes it with the canvas heading: a frontal world source moves right', async () => {
    const { src, fake, log } = make();
    await src.select('midi');
    for (const [cc, val] of pair(0, 12288)) fake.controlChange('MrHeadTracker', 1, cc, val);
    const R = composeWithUi(0, 0, log.orientation.at(-1).R);
    expect(azimuthDeg(mtv(R, [1, 0, 0]))).toBeCloseTo(-90, 10);
  });

  it('ticking "invert" applies at once, without waiting for the (still) tracker to send again', async () => {
    const { src, fake, log } = make();
    await src.select('midi');
    for (const [cc, val] of pair(0, 12288)) fake.controlChange('MrHeadTracker', 1, cc, val); // yaw +90°
    const before = log.orientation.length;
    src.setCorrection({ invert: true });
    expect(log.orientation.length).toBe(before + 1);
    // Inverted, the same message means the head turned the other way: yaw -90°.
    expect(log.orientation.at(-1).yaw / DEG).toBeCloseTo(-90, 6);
  });

  it('recentre makes the current head direction straight ahead', async () => {
    const { src, fake, log } = make();
    await src.select('midi');
    for (const [cc, val] of pair(0, 12288)) fake.controlChange('MrHeadTracker', 1, cc, val);
    src.recentre();
    expect(rotationDistance(log.orientation.at(-1).R, IDENTITY)).toBeLessThan(1e-12);
  });

  it("'phone' recentres the compass heading on its first reading", async () => {
    const { src, target, log } = make();
    expect(await src.select('phone')).toBe(true);
    target.dispatchEvent(new OrientationEvent(200, 90, 0));
    expect(rotationDistance(log.orientation.at(-1).R, IDENTITY)).toBeLessThan(1e-12);
    target.dispatchEvent(new OrientationEvent(230, 90, 0)); // 30° to the left
    expect(log.orientation.at(-1).yaw / DEG).toBeCloseTo(30, 9);
    expect(log.orientation.at(-1).source).toBe('phone');
  });

  it("switching source stops the previous one; 'none' hands the head back to the UI", async () => {
    const { src, fake, target, log } = make();
    await src.select('midi');
    await src.select('phone');
    expect(src.active).toBe('phone');
    expect(WebMidi.enabled).toBe(false);
    const n = log.orientation.length;
    for (const [cc, val] of pair(0, 12288)) fake.controlChange('MrHeadTracker', 1, cc, val);
    expect(log.orientation).toHaveLength(n);
    await src.select('none');
    target.dispatchEvent(new OrientationEvent(0, 90, 0));
    const last = log.orientation.at(-1);
    expect(last.source).toBe('none');
    expect(rotationDistance(last.R, IDENTITY)).toBe(0);
  });

  it('relays hot-plug status and device errors with the source named', async () => {
    const { src, fake, log } = make();
    await src.select('midi');
    await settle();
    fake.unplug('MrHeadTracker');
    await settle();
    expect(log.status.at(-1)).toMatchObject({ source: 'midi', state: 'disconnected' });
    await src.select('none');

    const denied = createHeadSource({ midi: { requestMIDIAccessFunction: createFakeMidi({ failWith: 'NotAllowedError' }).requestMIDIAccessFunction } });
    sources.push(denied);
    const dlog = record(denied);
    expect(await denied.select('midi')).toBe(false);
    expect(denied.active).toBe('none');
    expect(dlog.error[0]).toMatchObject({ source: 'midi', code: 'denied' });
  });

  it('rejects an unknown source', async () => {
    const { src } = make();
    await expect(src.select(/** @type {any} */ ('webcam'))).rejects.toThrow(/'none', 'midi' or 'phone'/);
  });
});

describe('status of a source that starts synchronously', () => {
  it("relays the phone's 'waiting' status", async () => {
    const target = new EventTarget();
    const src = createHeadSource({ phone: { target, DeviceOrientationEvent: OrientationEvent } });
    sources.push(src);
    const log = record(src);
    await src.select('phone');
    expect(log.status[0]).toMatchObject({ source: 'phone', state: 'waiting' });
  });
});
