// The Vite dev server and the headless Chromium page the cases run in. Every call into the page has
// a timeout; after a timeout the page is thrown away and a fresh one opened, so one hung render
// cannot stall or skew the rest.
import { createServer } from 'vite';
import { chromium } from 'playwright-core';
import { rendererPids, snapshot, cpuMsBetween, available } from './cpuProbe.js';

const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];

export const PAGE_PATH = '/bench/page/index.html';

export class BenchSession {
  /** @param {string} root */
  constructor(root) {
    this.root = root;
    this.server = null;
    this.browser = null;
    this.page = null;
    this.url = '';
    /** @type {Record<string, Map<string, number>>} */
    this.snaps = {};
    this.cpuAvailable = available();
    this.pageErrors = [];
  }

  async start() {
    this.server = await createServer({
      root: this.root,
      logLevel: 'warn',
      clearScreen: false,
      server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false, watch: null },
      // Found up front, so Vite never reloads the page mid-run to add a dependency.
      optimizeDeps: { entries: ['bench/page/index.html'], include: ['resonance-audio', 'ambisonics', 'h5wasm'] },
    });
    await this.server.listen();
    const address = this.server.httpServer.address();
    if (!address || typeof address !== 'object') throw new Error('the Vite dev server did not report a port');
    this.url = `http://127.0.0.1:${address.port}${PAGE_PATH}`;
    this.browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: ARGS });
    await this.openPage();
  }

  async openPage() {
    if (this.page) await this.page.close().catch(() => {});
    const page = await this.browser.newPage();
    page.on('pageerror', (e) => this.pageErrors.push(String(e)));
    await page.exposeFunction('benchCpu', (/** @type {string} */ what) => { this.snaps[what] = snapshot(this.pids); });
    await page.goto(this.url, { timeout: 120_000 });
    await page.waitForFunction(() => document.getElementById('state')?.textContent === 'ready', null, { timeout: 120_000 });
    this.page = page;
    this.pids = rendererPids();
  }

  /**
   * @param {string} name  window.bench method
   * @param {unknown} arg
   * @param {number} timeoutMs
   * @returns {Promise<{ok:boolean, value?:any, cpuMs?:number|null, cpuMarks?:Record<string, number>, error?:string}>}
   *   ok false: error says why; cpuMarks: render-thread CPU ms from the "start" probe to each other probe
   */
  async call(name, arg, timeoutMs) {
    this.snaps = {};
    let timer;
    const timeout = new Promise((resolve) => {
      timer = setTimeout(() => resolve({ ok: false, error: `${name}: no answer within ${Math.round(timeoutMs / 1000)} s`, hung: true }), timeoutMs);
    });
    const run = this.page.evaluate((/** @type {[string, any]} */ [n, a]) => /** @type {any} */ (window).bench[n](a), /** @type {[string, any]} */ ([name, arg]))
      .catch((e) => ({ ok: false, error: `${name}: ${e.message}` }));
    const r = await Promise.race([run, timeout]);
    clearTimeout(timer);
    if (r.hung) await this.openPage();
    if (!r.ok) return r;
    const { start, end } = this.snaps;
    const cpuMs = this.cpuAvailable && start && end && start.size + end.size > 0 ? cpuMsBetween(start, end) : null;
    /** @type {Record<string, number>} */
    const cpuMarks = {};
    if (cpuMs !== null) for (const [name, snap] of Object.entries(this.snaps)) if (name !== 'start') cpuMarks[name] = cpuMsBetween(start, snap);
    return { ok: true, value: r.value, cpuMs, cpuMarks };
  }

  async close() {
    await this.browser?.close().catch(() => {});
    await this.server?.close().catch(() => {});
  }
}
