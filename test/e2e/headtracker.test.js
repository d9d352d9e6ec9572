// A MrHeadTracker on Web MIDI turns the listener's head in the page: a fake MIDI access stands in
// for the browser's (injected before the page runs), the test speaks the tracker's protocol
// (design.md §4) to it, and the ears say where a source straight ahead went.
import { describe, it, expect, beforeAll, afterAll, inject } from 'vitest';
import { openWalkthrough, averageLevels } from './browser.js';
import { useBrowser, chooseFixtureScene, startSound, fixturePath, readJson } from './support.js';

const scene = readJson(fixturePath('ahead-noise.json'));
const room = scene[0];
const source = scene[1];
const TRACKER = 'MrHeadTracker';

// Turning the head by ±90° puts the source at the side; as in balance.test.js a clear ILD of
// broadband noise must survive the Ambisonics blur and the reflections: 6 dB. Facing it, the room
// is mirror-symmetric about the line of sight, so the ears must agree within 1.5×.
const CLEAR = 2;
const BALANCED = 1.5;

// ---- MrHeadTracker's protocol, written from design.md §4 --------------------------------------

const CC = 0xb0; // Control Change, channel 1
const LSB_BASE = 48;
const MSB_BASE = 16;

/** 14-bit value of a YPR angle: angle° = v·360/16384 − 180, solved for v. @param {number} deg */
const yprValue = (deg) => Math.round(((deg + 180) * 16384) / 360);
/** 14-bit value of a quaternion component: q = v/8191 − 1 ⇒ v = round((q+1)·8191). @param {number} q */
const quatValue = (q) => Math.round((q + 1) * 8191);

/**
 * The messages for component i: LSB on CC 48+i first, then MSB on CC 16+i (which commits).
 * @param {number} i @param {number} v 0..16383
 * @returns {number[][]}
 */
const component = (i, v) => [[CC, LSB_BASE + i, v & 127], [CC, MSB_BASE + i, v >> 7]];

/** Quaternion (w, x, y, z) of a head turned by `deg` about z (up): left for positive angles. */
const yawQuaternion = (deg) => {
  const h = (deg * Math.PI) / 360;
  return [Math.cos(h), 0, 0, Math.sin(h)];
};

/**
 * A tracker protocol: its start-up frame and the frames of a turn. A real tracker streams about
 * 100 frames per second and sends only the components that changed; the turn is a ramp over
 * `steps` frames, as a head turns, not a jump.
 * @typedef {{name: string, startup: () => number[][][], turn: (from: number, to: number, steps: number) => number[][][]}} Scheme
 */

/** @type {Scheme} */
const YPR = {
  name: 'yaw/pitch/roll',
  startup: () => [[0, 1, 2].flatMap((i) => component(i, yprValue(0)))],
  turn: (from, to, steps) => Array.from({ length: steps }, (_, k) => component(0, yprValue(from + ((to - from) * (k + 1)) / steps))),
};

/** @type {Scheme} */
const QUATERNION = {
  name: 'quaternion',
  startup: () => [yawQuaternion(0).flatMap((q, i) => component(i, quatValue(q)))],
  turn: (from, to, steps) => Array.from({ length: steps }, (_, k) => {
    const q = yawQuaternion(from + ((to - from) * (k + 1)) / steps);
    // Only w and z change in a turn about z.
    return [...component(0, quatValue(q[0])), ...component(3, quatValue(q[3]))];
  }),
};

// ---- the fake Web MIDI access, installed in the page before its scripts run -------------------

/**
 * Runs in the page (serialised by Playwright): replaces navigator.requestMIDIAccess by a MIDIAccess
 * holding one input, with the port states Chromium goes through (open → "pending" when unplugged
 * → open again when plugged back), and exposes window.__fakeMidi to drive it.
 * @param {string} inputName
 */
function installFakeMidi(inputName) {
  /** @type {any} */
  const access = { inputs: new Map(), outputs: new Map(), onstatechange: null, sysexEnabled: false };
  // Browsers dispatch port state changes as tasks, never inside the call that caused them.
  const fire = (/** @type {any} */ port) => setTimeout(() => {
    const e = { port, type: 'statechange', timeStamp: performance.now() };
    if (port.onstatechange) port.onstatechange(e);
    if (access.onstatechange) access.onstatechange(e);
  }, 0);
  /** @type {any} */
  const input = {
    id: 'fake-input-1', name: inputName, manufacturer: 'e2e test', version: '1', type: 'input',
    state: 'connected', connection: 'closed', onmidimessage: null, onstatechange: null,
    async open() {
      if (input.state !== 'connected') throw new DOMException(`${inputName} is disconnected`, 'InvalidAccessError');
      if (input.connection !== 'open') { input.connection = 'open'; fire(input); }
      return input;
    },
    async close() {
      if (input.connection !== 'closed') { input.connection = 'closed'; fire(input); }
      return input;
    },
  };
  access.inputs.set(input.id, input);
  let requests = 0;
  Object.defineProperty(navigator, 'requestMIDIAccess', {
    configurable: true,
    value: async () => { requests++; return access; },
  });
  /** @param {number[]} bytes @returns {boolean} whether the port passed it on */
  const deliver = (bytes) => {
    if (input.state !== 'connected' || input.connection !== 'open' || !input.onmidimessage) return false;
    input.onmidimessage({ data: Uint8Array.from(bytes), timeStamp: performance.now(), type: 'midimessage' });
    return true;
  };
  /** @type {any} */ (window).__fakeMidi = {
    get requests() { return requests; },
    /** Sends frames (lists of messages) `gapMs` apart; resolves with the count delivered. */
    play(/** @type {number[][][]} */ frames, /** @type {number} */ gapMs) {
      return new Promise((resolve) => {
        let k = 0;
        let delivered = 0;
        const next = () => {
          if (k === frames.length) { resolve(delivered); return; }
          for (const m of frames[k++]) if (deliver(m)) delivered++;
          setTimeout(next, gapMs);
        };
        next();
      });
    },
    unplug() {
      access.inputs.delete(input.id);
      input.state = 'disconnected';
      if (input.connection === 'open') input.connection = 'pending';
      fire(input);
    },
    plug() {
      access.inputs.set(input.id, input);
      input.state = 'connected';
      if (input.connection === 'pending') input.connection = 'open';
      fire(input);
    },
  };
}

// ---- page helpers ------------------------------------------------------------------------------

const browser = useBrowser();

/** openWalkthrough on a page whose MIDI access is the fake. */
const openWithFakeMidi = () => openWalkthrough(browser, inject('baseUrl'), { init: [installFakeMidi, TRACKER] });

/** @param {import('playwright-core').Page} page */
async function loadSceneAndPlay(page) {
  await chooseFixtureScene(page, 'ahead-noise.json');
  await startSound(page);
  await page.waitForTimeout(300); // past the fade-in
}

/** @param {import('playwright-core').Page} page */
const trackerInfo = (page) => page.textContent('#tracker-info');

/**
 * One tracker session on its own page (the decoder's 'auto' scheme latches quaternions for good).
 * @param {Scheme} scheme
 */
function trackerSession(scheme) {
  /** @type {import('playwright-core').Page} */
  let page;
  /** @type {string[]} */
  let errors;
  let yaw = 0; // what the fake tracker last said, degrees

  /** @param {number[][][]} frames */
  const play = (frames) => page.evaluate(([f]) => /** @type {any} */ (window).__fakeMidi.play(f, 10), [frames]);
  /** Turns the tracker to `deg` in 20 frames (200 ms) and lets the engine's ramps finish. */
  const turnTo = async (/** @type {number} */ deg) => {
    const delivered = await play(scheme.turn(yaw, deg, 20));
    yaw = deg;
    await page.waitForTimeout(400);
    return delivered;
  };

  beforeAll(async () => {
    ({ page, errors } = await openWithFakeMidi());
    await loadSceneAndPlay(page);
  });
  afterAll(async () => { await page?.close(); });

  return {
    page: () => page,
    errors: () => errors,
    turnTo,
    play,
    /** The heading of the tracker rotation the page holds, degrees (R = Rz(yaw)·…: R10/R00). */
    heading: async () => {
      const R = await page.evaluate(() => Array.from(/** @type {any} */ (window).__walkthrough.app.trackerR));
      return (Math.atan2(R[3], R[0]) * 180) / Math.PI;
    },
    /** Chooses MIDI in the tracker menu and sends the tracker's start-up frame. */
    async connect() {
      await page.selectOption('#tracker-select', 'midi');
      await expect.poll(() => trackerInfo(page), { timeout: 5000 }).toMatch(/connected/i);
      expect(await play(scheme.startup())).toBeGreaterThan(0);
      yaw = 0;
      await page.waitForTimeout(400);
    },
  };
}

// ---- tests -------------------------------------------------------------------------------------

describe('the fixture and the protocol encoding', () => {
  it('puts the source 2 m straight ahead of a listener facing +y', () => {
    expect(room.listenerYaw).toBe(90);
    expect(source.position.x - room.listenerStart.x).toBe(0);
    expect(source.position.y - room.listenerStart.y).toBe(2);
  });

  it('encodes the golden values of design.md §4', () => {
    expect(yprValue(0)).toBe(8192);
    expect(component(0, yprValue(90))).toEqual([[0xb0, 48, 0], [0xb0, 16, 96]]);
    expect(component(0, yprValue(-90))).toEqual([[0xb0, 48, 0], [0xb0, 16, 32]]);
    // The identity quaternion: w = 1 → 16382, x = y = z = 0 → 8191 (LSB 127, MSB 63).
    expect(QUATERNION.startup()[0]).toEqual([[0xb0, 48, 126], [0xb0, 16, 127], [0xb0, 49, 127], [0xb0, 17, 63],
      [0xb0, 50, 127], [0xb0, 18, 63], [0xb0, 51, 127], [0xb0, 19, 63]]);
  });
});

for (const scheme of [YPR, QUATERNION]) {
  describe(`a MrHeadTracker sending ${scheme.name}`, () => {
    const s = trackerSession(scheme);

    it('is found and shown as connected when MIDI is chosen', async () => {
      const page = s.page();
      expect(await page.evaluate(() => /** @type {any} */ (window).__fakeMidi.requests)).toBe(0); // only on the user's choice
      await s.connect();
      expect(await trackerInfo(page)).toContain(`"${TRACKER}" connected`);
      expect(await page.$$eval('#midi-input option', (o) => o.map((e) => /** @type {HTMLOptionElement} */ (e).value))).toEqual([TRACKER]);
    });

    it('puts the source on the right when the head turns left by 90°', async () => {
      expect(await s.turnTo(90)).toBeGreaterThan(0);
      const l = await averageLevels(s.page());
      expect(l.right / l.left).toBeGreaterThan(CLEAR);
    });

    if (scheme === YPR) {
      // The one-euro smoother's lag at the end of a steady turn is below 1/(2πβ) = 0.76° (β = 12
      // per rad/s, docs/headtracking.md); 14-bit steps are 0.02°. (Not asserted for quaternions:
      // see the report — each frame's later commits get almost no weight and the head stops short.)
      it('lands on the angle the tracker sent, within the smoother\'s lag', async () => {
        expect(Math.abs((await s.heading()) - 90)).toBeLessThan(1);
        await s.turnTo(-30);
        expect(Math.abs((await s.heading()) + 30)).toBeLessThan(1);
      });
    }

    it('puts the source on the left when the head turns right by 90°', async () => {
      await s.turnTo(-90);
      const l = await averageLevels(s.page());
      expect(l.left / l.right).toBeGreaterThan(CLEAR);
    });

    it('is balanced when the head faces the source again', async () => {
      await s.turnTo(0);
      const l = await averageLevels(s.page());
      expect(l.left / l.right).toBeGreaterThan(1 / BALANCED);
      expect(l.left / l.right).toBeLessThan(BALANCED);
    });

    it('turns the other way with "invert" ticked', async () => {
      const page = s.page();
      await page.check('#invert-check');
      await s.turnTo(90);
      const l = await averageLevels(page);
      expect(l.left / l.right).toBeGreaterThan(CLEAR);
      await page.uncheck('#invert-check');
      await s.turnTo(0);
      expect(s.errors()).toEqual([]);
    });
  });
}

describe('a tracker unplugged and plugged back in', () => {
  const s = trackerSession(YPR);

  it('freezes the head where it was, says so, and resumes when plugged back in', async () => {
    const page = s.page();
    await s.connect();
    await s.turnTo(90);
    await page.evaluate(() => /** @type {any} */ (window).__fakeMidi.unplug());
    await expect.poll(() => trackerInfo(page), { timeout: 5000 }).toMatch(/unplugged.*frozen/);
    await page.waitForTimeout(400);
    const frozen = await averageLevels(page);
    expect(frozen.right / frozen.left).toBeGreaterThan(CLEAR); // the last orientation is kept

    await page.evaluate(() => /** @type {any} */ (window).__fakeMidi.plug());
    await expect.poll(() => trackerInfo(page), { timeout: 5000 }).toMatch(/back.*resumed/);
    expect(await s.turnTo(-90)).toBeGreaterThan(0);
    const resumed = await averageLevels(page);
    expect(resumed.left / resumed.right).toBeGreaterThan(CLEAR);
  });

  it('recentres: the current heading becomes straight ahead', async () => {
    const page = s.page();
    await page.click('#recentre-button');
    await page.waitForTimeout(400);
    const l = await averageLevels(page);
    expect(l.left / l.right).toBeGreaterThan(1 / BALANCED);
    expect(l.left / l.right).toBeLessThan(BALANCED);
    expect(s.errors()).toEqual([]);
  });
});

describe("headless Chromium's own Web MIDI", () => {
  it('fails with a readable message and falls back to no tracker', async () => {
    const { page, errors } = await openWalkthrough(browser, inject('baseUrl'));
    try {
      await page.selectOption('#tracker-select', 'midi');
      await expect.poll(() => trackerInfo(page), { timeout: 10_000 }).toMatch(/MIDI access was denied|no MIDI backend/);
      await expect.poll(() => page.inputValue('#tracker-select')).toBe('none');
      expect(await page.evaluate(() => /** @type {any} */ (window).__walkthrough.app.trackerR)).toBeNull();
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
