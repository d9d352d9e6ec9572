import { describe, it, expect } from 'vitest';
import {
  PHONE_DENIED, PHONE_NO_SENSOR, PHONE_UNSUPPORTED, createPhoneHeadTracker, phoneOrientationToMatrix, headFromDevice,
} from '../../src/headtracker/deviceOrientation.js';
import { yawPitchRoll } from '../../src/headtracker/orientation.js';
import { DEG, mv, rodrigues, seeded } from './reference.js';

/** A DeviceOrientationEvent stand-in for Node. */
class OrientationEvent extends Event {
  constructor(alpha, beta, gamma) {
    super('deviceorientation');
    Object.assign(this, { alpha, beta, gamma });
  }
}

function expectVec(a, b, tol = 1e-12) {
  for (let i = 0; i < 3; i++) expect(Math.abs(a[i] - b[i])).toBeLessThan(tol);
}

/**
 * The W3C definition, step by step: rotate the device frame about z by alpha, then about its new
 * x by beta, then about its new y by gamma. Returns the device axes in east-north-up coordinates.
 */
function deviceAxes(alpha, beta, gamma) {
  let x = [1, 0, 0], y = [0, 1, 0], z = [0, 0, 1];
  const step = (k, a) => { x = rodrigues(k, a, x); y = rodrigues(k, a, y); z = rodrigues(k, a, z); };
  step([0, 0, 1], alpha * DEG);
  step(x, beta * DEG);
  step(y, gamma * DEG);
  return { x, y, z };
}

describe('phone orientation → R_head (portrait, screen facing the user)', () => {
  it('upright facing north: nose north, left west, up up', () => {
    const R = phoneOrientationToMatrix(0, 90, 0);
    expectVec(mv(R, [1, 0, 0]), [0, 1, 0]);
    expectVec(mv(R, [0, 1, 0]), [-1, 0, 0]);
    expectVec(mv(R, [0, 0, 1]), [0, 0, 1]);
  });

  it('turning left (alpha +90°) faces west', () => {
    expectVec(mv(phoneOrientationToMatrix(90, 90, 0), [1, 0, 0]), [-1, 0, 0]);
  });

  it('looking down at a phone lying flat is pitch +90° (nose down)', () => {
    const R = phoneOrientationToMatrix(0, 0, 0);
    expectVec(mv(R, [1, 0, 0]), [0, 0, -1]);
    expect(yawPitchRoll(R).pitch / DEG).toBeCloseTo(90, 9);
  });

  it('matches the W3C intrinsic z-x′-y″ definition for any angles', () => {
    const rand = seeded(5);
    for (let n = 0; n < 30; n++) {
      const a = rand() * 360, b = rand() * 360 - 180, g = rand() * 180 - 90;
      const R = phoneOrientationToMatrix(a, b, g);
      const d = deviceAxes(a, b, g);
      expectVec(mv(R, [1, 0, 0]), d.z.map((c) => -c)); // front: into the screen
      expectVec(mv(R, [0, 1, 0]), d.x.map((c) => -c)); // left: the screen's left edge
      expectVec(mv(R, [0, 0, 1]), d.y); // up: the top of the phone
    }
  });

  it('rejects non-finite angles clearly', () => {
    expect(() => phoneOrientationToMatrix(0, NaN, 0)).toThrow(/beta must be a finite number of degrees/);
  });
});

describe('phone head tracker', () => {
  function record(t) {
    const log = { orientation: [], status: [], error: [] };
    for (const k of Object.keys(log)) t.on(k, (e) => log[k].push(e));
    return log;
  }

  it('emits R_head from deviceorientation events', async () => {
    const target = new EventTarget();
    const t = createPhoneHeadTracker({ target, DeviceOrientationEvent: OrientationEvent });
    const log = record(t);
    expect(await t.enable()).toBe(true);
    target.dispatchEvent(new OrientationEvent(90, 90, 0));
    expect(log.orientation).toHaveLength(1);
    expectVec(mv(log.orientation[0].R, [1, 0, 0]), [-1, 0, 0]);
    expect(log.status.at(-1).state).toBe('connected');
    await t.disable();
    target.dispatchEvent(new OrientationEvent(0, 90, 0));
    expect(log.orientation).toHaveLength(1);
  });

  it("asks for iOS' permission and reports a refusal", async () => {
    let asked = 0;
    class IosEvent extends OrientationEvent {
      static async requestPermission() { asked++; return 'denied'; }
    }
    const t = createPhoneHeadTracker({ target: new EventTarget(), DeviceOrientationEvent: IosEvent });
    const log = record(t);
    expect(await t.enable()).toBe(false);
    expect(asked).toBe(1);
    expect(log.error[0]).toMatchObject({ code: 'denied', message: PHONE_DENIED });
  });

  it('starts once iOS grants permission', async () => {
    class IosEvent extends OrientationEvent {
      static async requestPermission() { return 'granted'; }
    }
    const target = new EventTarget();
    const t = createPhoneHeadTracker({ target, DeviceOrientationEvent: IosEvent });
    const log = record(t);
    expect(await t.enable()).toBe(true);
    target.dispatchEvent(new OrientationEvent(0, 90, 0));
    expect(log.orientation).toHaveLength(1);
  });

  it('a permission request outside a gesture (rejected) says a tap is needed', async () => {
    class IosEvent extends OrientationEvent {
      static async requestPermission() { throw new Error('NotAllowedError'); }
    }
    const t = createPhoneHeadTracker({ target: new EventTarget(), DeviceOrientationEvent: IosEvent });
    const log = record(t);
    expect(await t.enable()).toBe(false);
    expect(log.error[0].message).toMatch(/must come from a tap/);
  });

  it('without DeviceOrientationEvent it says so', async () => {
    const t = createPhoneHeadTracker({ target: new EventTarget(), DeviceOrientationEvent: undefined });
    const log = record(t);
    expect(await t.enable()).toBe(false);
    expect(log.error[0]).toMatchObject({ code: 'unsupported', message: PHONE_UNSUPPORTED });
  });

  it('a desktop without a sensor (null angles) is reported once, never as NaN', async () => {
    const target = new EventTarget();
    const t = createPhoneHeadTracker({ target, DeviceOrientationEvent: OrientationEvent });
    const log = record(t);
    await t.enable();
    target.dispatchEvent(new OrientationEvent(null, null, null));
    target.dispatchEvent(new OrientationEvent(null, null, null));
    expect(log.orientation).toHaveLength(0);
    expect(log.error).toHaveLength(1);
    expect(log.error[0].message).toBe(PHONE_NO_SENSOR);
  });
});

describe('phone in landscape', () => {
  // Turning the phone in the hands by θ about the axis through the screen (towards the user)
  // while the screen follows (screen.orientation.angle = θ) must not turn the head.
  const rz = (deg) => { const a = (deg * Math.PI) / 180; return [Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1]; };
  const mul = (a, b) => Array.from({ length: 9 }, (_, k) => {
    const i = Math.floor(k / 3), j = k % 3;
    return a[i * 3] * b[j] + a[i * 3 + 1] * b[3 + j] + a[i * 3 + 2] * b[6 + j];
  });
  it('R_head is unchanged when the device turns by the screen angle', () => {
    for (const [a, b, g] of [[0, 90, 0], [37, 80, -12], [200, 60, 25]]) {
      const portrait = phoneOrientationToMatrix(a, b, g, 0);
      const d = (x) => (x * Math.PI) / 180;
      // R_device = Rz(alpha)·Rx(beta)·Ry(gamma), written out here independently.
      const rx = (t) => [1, 0, 0, 0, Math.cos(t), -Math.sin(t), 0, Math.sin(t), Math.cos(t)];
      const ry = (t) => [Math.cos(t), 0, Math.sin(t), 0, 1, 0, -Math.sin(t), 0, Math.cos(t)];
      const device = mul(mul(rz(a), rx(d(b))), ry(d(g)));
      for (const theta of [90, 180, 270, -90]) {
        const turned = headFromDevice(mul(device, rz(theta)), theta);
        for (let k = 0; k < 9; k++) expect(turned[k]).toBeCloseTo(portrait[k], 10);
      }
    }
  });
});
