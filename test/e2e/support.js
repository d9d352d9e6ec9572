// The set-up every end-to-end file shares: where the fixtures are, a Chromium (and a page) opened
// for the whole file by vitest hooks, and the checks several files make the same way.
import { beforeAll, afterAll, expect, inject } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { launchChromium, openWalkthrough, waitForSound } from './browser.js';

/** @typedef {import('playwright-core').Browser} Browser */
/** @typedef {import('playwright-core').Page} Page */

/** @param {string} path relative to the repository root @returns {string} absolute file path */
export const repoPath = (path) => fileURLToPath(new URL(`../../${path}`, import.meta.url));

/** @param {string} name a file in test/e2e/fixtures @returns {string} absolute file path */
export const fixturePath = (name) => fileURLToPath(new URL(`fixtures/${name}`, import.meta.url));

/** @param {string} path @returns {any} */
export const readJson = (path) => JSON.parse(readFileSync(path, 'utf8'));

/**
 * Loudspeakers a scene file asks for, counted here from docs/conventions.md rather than asked of
 * the page: a mono source is one, a four-channel array four, the room and the rest none.
 * @param {{type: string}[]} scene
 * @returns {number}
 */
export const speakerCount = (scene) => scene.reduce((n, o) => n + (o.type === 'mono' ? 1 : o.type === 'fourChannelArray' ? 4 : 0), 0);

/**
 * A stand-in for an object that only exists once a beforeAll hook has run. Test files are
 * collected before any hook runs, so without it each file would declare `let page` and reassign
 * it; the stand-in forwards every use to the live object instead, and says so when used too early.
 * @template {object} T
 * @param {string} what
 * @param {() => T | undefined} current
 * @returns {T}
 */
function lateBound(what, current) {
  const stand = new Proxy({}, {
    get(_, key) {
      // `await` on the stand-in must not open anything: it is not a promise.
      if (key === 'then') return undefined;
      const target = current();
      if (!target) throw new Error(`the ${what} is opened in beforeAll: use it inside a test or a hook, not while the file is collected`);
      const value = Reflect.get(target, key);
      return typeof value === 'function' ? value.bind(target) : value;
    },
  });
  return /** @type {T} */ (/** @type {unknown} */ (stand));
}

/**
 * Launches Chromium before the file's tests and closes it after them.
 * @returns {Browser} usable from the first hook on
 */
export function useBrowser() {
  /** @type {Browser | undefined} */
  let browser;
  beforeAll(async () => { browser = await launchChromium(); });
  afterAll(async () => { await browser?.close(); });
  return lateBound('browser', () => browser);
}

/**
 * Chooses a fixture scene and its audio with the file picker, and waits until the page plays it
 * (a hook may call this: it waits with waitForFunction, not expect.poll).
 * @param {Page} page
 * @param {string} name a scene JSON in test/e2e/fixtures whose audio is noise-mono.wav
 */
export async function chooseFixtureScene(page, name) {
  const first = readJson(fixturePath(name))[1].name;
  await page.setInputFiles('#scene-file', [fixturePath(name), fixturePath('noise-mono.wav')]);
  await page.waitForFunction((n) => /** @type {any} */ (window).__walkthrough.app.scene?.objects[0]?.name === n,
    first, { timeout: 10_000 });
}

/**
 * Presses Start and waits until both ears are above 1e-3 RMS.
 * @param {Page} page
 */
export async function startSound(page) {
  await page.click('#play-button');
  await waitForSound(page, 1e-3, 5000);
}

/**
 * One Chromium and one Walkthrough page for the whole file, opened in beforeAll (waiting for the
 * default HRTF and scene), closed in afterAll.
 * @param {{scene?: string, play?: boolean}} [options] scene: a fixture scene chosen with the file
 *   picker once the page is up; play: Start pressed and sound waited for last
 * @returns {{page: Page, errors: string[], app: (fn: () => any) => Promise<any>}} the page, the
 *   page and console errors it raised so far, and a shorthand to evaluate `fn` in it
 */
export function useWalkthrough({ scene, play = false } = {}) {
  /** @type {Browser | undefined} */
  let browser;
  /** @type {Page | undefined} */
  let opened;
  /** @type {string[]} */
  const errors = [];
  beforeAll(async () => {
    browser = await launchChromium();
    ({ page: opened } = await openWalkthrough(browser, inject('baseUrl'), { errors }));
    if (scene) await chooseFixtureScene(opened, scene);
    if (play) await startSound(opened);
  });
  afterAll(async () => { await browser?.close(); });
  const page = lateBound('page', () => opened);
  return { page, errors, app: (fn) => page.evaluate(fn) };
}

/**
 * The sound flows now: both ears above 1e-3 RMS, and the analyser window keeps changing (a frozen
 * meter would repeat its last block).
 * @param {Page} page
 * @param {number} [settleMs] wait first, e.g. past a crossfade to a new graph
 */
export async function expectFlowing(page, settleMs = 0) {
  if (settleMs > 0) await page.waitForTimeout(settleMs);
  const a = await waitForSound(page, 1e-3, 3000);
  await page.waitForTimeout(120);
  const b = await waitForSound(page, 1e-3, 3000);
  expect(b).not.toEqual(a);
}
