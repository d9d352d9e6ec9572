// A phone as the head tracker, through the DeviceOrientation event.
//
// W3C frames: the device frame has x to the right of the screen, y up along the screen, z out of
// the screen towards the viewer; the earth frame is x east, y north, z up; the event's angles
// compose as R_device = Rz(alpha)·Rx(beta)·Ry(gamma) (intrinsic z-x'-y'', device → earth).
// The phone is held in portrait, screen facing the user, so the user looks through the phone:
// head front = −z_device, head left = −x_device, head up = +y_device. With M the head axes written
// in device coordinates (its columns), R_head = R_device·M. Upright facing north (alpha 0,
// beta 90°, gamma 0) this is Rz(90°): our world azimuth of north in an east-north-up frame. The
// compass heading means nothing in the virtual room, so the source recentres yaw on its first
// sample (pipeline autoRecentre). In landscape the browser turns the screen's axes by
// screen.orientation.angle θ about z (the device turned counter-clockwise by θ as seen by the user):
// the head axes are taken in the screen's frame, R_head = R_device·Rz(−θ)·M, so turning the
// phone in the hands does not turn the head.

import { createEmitter } from './emitter.js';
import { multiply, rotX, rotY, rotZ } from './rotation.js';

const DEG = Math.PI / 180;

export const PHONE_UNSUPPORTED = 'Phone orientation is not available: this browser has no DeviceOrientationEvent (use a phone or tablet browser, over https)';
export const PHONE_DENIED = 'Motion and orientation access was denied: allow it for this site (iOS: Settings › Safari › Motion & Orientation Access), then try again';
export const PHONE_NO_SENSOR = 'This device reports no orientation sensor (the orientation event carries no angles): use a phone or tablet';

/** Head axes (front, left, up) as columns, in device coordinates. */
const HEAD_IN_DEVICE = new Float64Array([
  0, -1, 0,
  0, 0, 1,
  -1, 0, 0,
]);

/**
 * R_head (head frame x front, y left, z up → east-north-up) of a DeviceOrientation reading.
 * @param {number} alpha degrees, rotation about the earth's z
 * @param {number} beta degrees, about the device's x
 * @param {number} gamma degrees, about the device's y
 * @param {number} [screenAngle] degrees, screen.orientation.angle (0 portrait, 90/270 landscape)
 * @returns {Float64Array}
 */
export function phoneOrientationToMatrix(alpha, beta, gamma, screenAngle = 0) {
  for (const [n, v] of /** @type {[string, number][]} */ ([['alpha', alpha], ['beta', beta], ['gamma', gamma], ['screen angle', screenAngle]])) {
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`device orientation ${n} must be a finite number of degrees, got ${v}`);
  }
  const device = multiply(multiply(rotZ(alpha * DEG), rotX(beta * DEG)), rotY(gamma * DEG));
  return headFromDevice(device, screenAngle);
}

/**
 * @param {ArrayLike<number>} device R_device (device → earth), row-major
 * @param {number} screenAngle degrees
 * @returns {Float64Array}
 */
export function headFromDevice(device, screenAngle) {
  return multiply(multiply(device, rotZ(-screenAngle * DEG)), HEAD_IN_DEVICE);
}

/** The screen's rotation against the device's natural orientation, degrees (0 if unknown). */
function currentScreenAngle() {
  const g = /** @type {any} */ (globalThis);
  const a = g.screen?.orientation?.angle ?? g.orientation; // window.orientation: older iOS Safari
  return typeof a === 'number' && Number.isFinite(a) ? a : 0;
}

/**
 * @typedef {object} PhoneTrackerOptions
 * @property {EventTarget} [target] where 'deviceorientation' is dispatched (default window)
 * @property {any} [DeviceOrientationEvent] the constructor, for its iOS requestPermission (default global)
 */

/** @param {PhoneTrackerOptions} [options] */
export function createPhoneHeadTracker(options = {}) {
  /** @type {ReturnType<typeof createEmitter<{orientation: {R: Float64Array, time: number}, status: {state: string, input: string|null, message: string}, error: {code: string, message: string, cause: unknown}}>>} */
  const events = createEmitter();
  const target = 'target' in options ? options.target : globalThis.window;
  const Ctor = 'DeviceOrientationEvent' in options ? options.DeviceOrientationEvent : globalThis.DeviceOrientationEvent;
  let enabled = false;
  let warnedNoSensor = false;
  let gotData = false;

  /** @param {any} e */
  function onOrientation(e) {
    const { alpha, beta, gamma } = e;
    if (alpha == null || beta == null || gamma == null) {
      // Desktop Chrome fires one event with null angles when there is no sensor.
      if (!warnedNoSensor) {
        warnedNoSensor = true;
        events.emit('error', { code: 'no-sensor', message: PHONE_NO_SENSOR, cause: null });
      }
      return;
    }
    let R;
    try {
      R = phoneOrientationToMatrix(alpha, beta, gamma, currentScreenAngle());
    } catch (err) {
      events.emit('error', { code: 'failed', message: `Ignored a malformed orientation reading: ${err.message}`, cause: err });
      return;
    }
    if (!gotData) {
      gotData = true;
      events.emit('status', { state: 'connected', input: 'phone', message: 'Phone orientation is driving the head' });
    }
    events.emit('orientation', { R, time: typeof e.timeStamp === 'number' ? e.timeStamp : performance.now() });
  }

  return {
    /**
     * Call from a user gesture: iOS only shows its permission prompt from one, and the
     * permission request is the first thing done here so the gesture is still active.
     * @returns {Promise<boolean>}
     */
    async enable() {
      if (enabled) return true;
      if (!target || typeof target.addEventListener !== 'function' || typeof Ctor !== 'function') {
        events.emit('error', { code: 'unsupported', message: PHONE_UNSUPPORTED, cause: null });
        return false;
      }
      if (typeof Ctor.requestPermission === 'function') {
        let answer;
        try {
          answer = await Ctor.requestPermission();
        } catch (err) {
          // Safari rejects when not called from a gesture: the same remedy as a refusal, but say so.
          events.emit('error', { code: 'denied', message: `${PHONE_DENIED} (the request must come from a tap)`, cause: err });
          return false;
        }
        if (answer !== 'granted') {
          events.emit('error', { code: 'denied', message: PHONE_DENIED, cause: answer });
          return false;
        }
      }
      target.addEventListener('deviceorientation', onOrientation);
      enabled = true;
      gotData = false;
      warnedNoSensor = false;
      events.emit('status', { state: 'waiting', input: 'phone', message: 'Waiting for the phone orientation sensor' });
      return true;
    },
    async disable() {
      if (!enabled) return;
      target.removeEventListener('deviceorientation', onOrientation);
      enabled = false;
      events.emit('status', { state: 'off', input: null, message: 'Phone orientation off' });
    },
    on: events.on,
  };
}
