// npm run bench [-- --quick]: performance of the engine and two baselines in headless Chromium.
// Writes bench/results/latest.{json,md,svg}. Exits non-zero on any error or node-count mismatch,
// and is killed by a global timeout rather than ever hanging. How to read it: docs/bench.md.
import { readdirSync, writeFileSync, mkdirSync, existsSync } from 'node:fs';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { dirname, join, resolve } from 'node:path';
import { BenchSession } from './lib/session.js';
import { runSweep, RATE } from './lib/sweep.js';
import { K_FULL, K_QUICK, LAYOUTS_FULL, LAYOUTS_QUICK, modeLimits } from './lib/grid.js';
import { capacities, ratios } from './lib/analyse.js';
import { bundleSize } from './lib/bundleSize.js';
import { machineInfo } from './lib/machine.js';
import { peakRss } from './lib/cpuProbe.js';
import { reportMarkdown } from './lib/reportMd.js';
import { chartSvg } from './lib/svgChart.js';
import { pruningRows, countRows, encoderRows, silenceRow } from './lib/pruning.js';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..');
const quick = process.argv.includes('--quick');
const lim = modeLimits(quick);
const HARD_LIMIT_MS = quick ? 170_000 : 540_000;
const t0 = Date.now();
// The sample-by-sample encoder check: walking, reflections, NFC lanes — every route through eq. (1).
const ENCODER_CHECK = { type: '3D', order: 3, imageOrder: 1, nfc: true, K: 4, duration: 0.5 };
const ENCODER_TOLERANCE = 1e-4;
const SILENCE_CASE = { type: '3D', order: 3, imageOrder: 1, nfc: true, K: 4, soundSeconds: 1 };

/**
 * Settings the GainNode encoder is measured at (a subset of the worklet's).
 * @param {boolean} q quick
 * @param {0|1|2} io
 * @returns {import('./lib/grid.js').Layout[]}
 */
function nodesLayouts(q, io) {
  if (q) return io === 0 ? [{ type: '3D', order: 4 }] : [];
  if (io === 0) return [{ type: '3D', order: 1 }, { type: '3D', order: 3 }, { type: '3D', order: 4 }, { type: '2D', order: 15 }, { type: 'mixed', order: 10 }];
  return io === 1 ? [{ type: '3D', order: 3 }] : [];
}
const log = (m) => console.log(m);

const hard = setTimeout(() => {
  console.error(`bench: global timeout after ${HARD_LIMIT_MS / 1000} s — aborting (the browser is closed on exit)`);
  process.exit(2);
}, HARD_LIMIT_MS);

/** @param {string} script @param {string[]} args @param {number} ms */
function runNode(script, args, ms) {
  return new Promise((res) => {
    const child = spawn(process.execPath, [script, ...args], { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    child.stdout.on('data', (d) => { out += d; });
    child.stderr.on('data', (d) => { err += d; });
    const timer = setTimeout(() => { child.kill('SIGKILL'); }, ms);
    child.on('close', (code) => { clearTimeout(timer); res({ code, out, err }); });
  });
}

async function main() {
  const errors = [];
  const R = { mode: quick ? 'quick' : 'full', date: new Date().toISOString(), sampleRate: RATE, quantumUs: (128 / RATE) * 1e6, errors };

  log(`bundle: vite build into a temporary folder… (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
  try {
    R.bundle = await bundleSize(root);
  } catch (e) {
    errors.push(`bundle build failed: ${e.message}`);
    R.bundle = null;
  }

  const session = new BenchSession(root);
  try {
    await session.start();
    R.cpuProbe = session.cpuAvailable && session.pids.length > 0;
    if (!R.cpuProbe) errors.push('render-thread CPU probe unavailable: numbers fall back to wall time');
    const ua = await session.page.evaluate(() => navigator.userAgent);
    R.machine = machineInfo(session.browser.version(), ua);
    const layouts = quick ? LAYOUTS_QUICK : LAYOUTS_FULL;
    const must = async (name, arg, ms) => {
      const r = await session.call(name, arg, ms);
      if (!r.ok) { errors.push(`${name}: ${r.error}`); return null; }
      return r.value;
    };

    log(`setup: SOFA reads, decoder designs, resampling… (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
    const sofaFiles = readdirSync(join(root, 'hrtf')).filter((f) => f.endsWith('.sofa')).sort().map((f) => `/hrtf/${f}`);
    R.sofa = (await must('sofa', [sofaFiles], 180_000)) ?? [];
    const designLayouts = (quick ? [1, 4] : [1, 2, 3, 4]).map((order) => ({ type: '3D', order }));
    R.design = (await must('design', [designLayouts, ['vls', 'magls']], 180_000)) ?? [];
    R.resample = await must('resample', [{ type: '3D', order: 4 }, 44100], 60_000);
    await must('prepare', [layouts], 180_000);

    log(`start-up: demo scenes… (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
    const scenes = readdirSync(join(root, 'scenes')).filter((f) => f.endsWith('.json')).sort();
    R.startup = [];
    for (const f of scenes) {
      const s = await must('startup', [`/scenes/${f}`, 60_000], 90_000);
      if (s) {
        R.startup.push(s);
        if (!s.countsMatch) errors.push(`NODE COUNT MISMATCH for scenes/${f}: plan ${JSON.stringify(s.planCounts)} vs built ${JSON.stringify(s.builtCounts)}`);
      }
    }

    const deadline = t0 + lim.budgetMs;
    const sctx = { deadline, errors, log };
    const ks = quick ? K_QUICK : K_FULL;
    /** @type {import('./lib/sweep.js').SweepSetting[]} */
    const settings = [];
    // By image order, baselines next to ours: if the time budget runs out, image order 2 goes first.
    // The GainNode encoder (the default where there is no AudioWorklet) for comparison, at a few of
    // the same settings: its node count makes it the slow sweep.
    for (const io of /** @type {(0|1|2)[]} */ ([0, 1, 2])) {
      for (const l of layouts) {
        if (quick && io > 0 && !(l.type === '3D' && l.order === 4)) continue;
        settings.push({ engine: 'ours', ...l, imageOrder: io, encoder: 'worklet' });
      }
      if (io === 0 || !quick) settings.push({ engine: 'panner', type: '3D', order: 1, imageOrder: io });
      if (io === 0) for (const order of [1, 3]) settings.push({ engine: 'resonance', type: '3D', order, imageOrder: 0 });
      for (const l of nodesLayouts(quick, io)) settings.push({ engine: 'ours', ...l, imageOrder: io, encoder: 'nodes' });
    }
    // Pruning rows: the same scene with NFC on every object, and with the listener standing still.
    /** @type {import('./lib/sweep.js').SweepSetting} */
    const pruneSetting = { engine: 'ours', type: '3D', order: 3, imageOrder: 0, encoder: 'worklet' };
    const pruneKs = quick ? [1, 16] : [1, 4, 16];
    R.sweeps = [];
    for (const s of settings) {
      log(`sweep: ${s.engine} ${s.type} N=${s.order} io=${s.imageOrder} (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
      R.sweeps.push(await runSweep(session, s, ks, lim, sctx));
    }
    /** @type {import('./lib/sweep.js').SweepSetting[]} */
    const extra = [
      { ...pruneSetting, nfc: true },
      { ...pruneSetting, still: true },
    ];
    if (!layouts.some((l) => l.type === '3D' && l.order === 3)) extra.unshift({ ...pruneSetting });
    for (const s of extra) {
      log(`sweep: ours 3D N=3 io=0${s.nfc ? ' NFC' : ''}${s.still ? ' still' : ''}`);
      R.sweeps.push(await runSweep(session, s, pruneKs, lim, { ...sctx, deadline: deadline + (quick ? 8_000 : 30_000) }));
    }

    log(`encoders: worklet against GainNodes, sample by sample… (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
    const check = await must('encoderCheck', { ...ENCODER_CHECK, timeoutMs: 60_000 }, 120_000);
    if (check) {
      R.encoderCheck = check;
      log(`  max |worklet − nodes| = ${check.maxDiff.toExponential(2)} (peak ${check.peak.toFixed(3)}); without waiting for the worklet: ${check.maxDiffNoSync.toExponential(2)}`);
      if (check.encoders.worklet !== 'worklet' || check.encoders.nodes !== 'nodes') errors.push(`encoder check: asked for worklet/nodes, built ${JSON.stringify(check.encoders)}`);
      if (!(check.peak > 1e-3)) errors.push(`encoder check: the output is silent (peak ${check.peak})`);
      if (!(check.maxDiff <= ENCODER_TOLERANCE)) errors.push(`encoder check: worklet and GainNode encoders differ by ${check.maxDiff} (> ${ENCODER_TOLERANCE})`);
    }

    log(`silence after sound (denormals)… (${((Date.now() - t0) / 1000).toFixed(0)} s)`);
    R.silence = [];
    for (const encoder of /** @type {const} */ (['worklet', 'nodes'])) {
      const spec = { ...SILENCE_CASE, encoder, duration: SILENCE_CASE.soundSeconds + 0.5 + (quick ? 2 : 5), timeoutMs: 90_000 };
      const r = await session.call('silence', spec, 120_000);
      if (!r.ok) { errors.push(`silence: ${r.error}`); continue; }
      const row = silenceRow(r.value, r.cpuMs ?? null, r.cpuMarks ?? {});
      R.silence.push(row);
      if (!r.value.peakOk) errors.push(`silence (${encoder}): the output is silent or not finite`);
      if (!Number.isFinite(r.value.silentPeak)) errors.push(`silence (${encoder}): non-finite output during the silence`);
      log(`  ${encoder}: sound ${row.soundMsPerSecond?.toFixed(1) ?? '–'} ms CPU per audio second, silence ${row.silenceMsPerSecond?.toFixed(1) ?? '–'} (ratio ${row.ratio?.toFixed(2) ?? '–'}), ${row.subnormal} subnormal samples`);
    }

    log('node counts…');
    R.countCases = [];
    for (const c of [
      { K: 16, type: '3D', order: 3, imageOrder: 0, nfc: false },
      { K: 16, type: '3D', order: 3, imageOrder: 0, nfc: true },
      { K: 16, type: '3D', order: 3, imageOrder: 1, nfc: false },
      { K: 16, type: '3D', order: 3, imageOrder: 2, nfc: true },
      { K: 4, type: 'mixed', order: 10, imageOrder: 1, nfc: true },
      { K: 4, type: '2D', order: 15, imageOrder: 2, nfc: false },
    ]) {
      const v = await must('counts', c, 60_000);
      if (v) {
        R.countCases.push(v);
        if (!v.countsMatch) errors.push(`NODE COUNT MISMATCH for ${JSON.stringify(c)}`);
      }
    }

    const heap = await must('heap', null, 10_000);
    const heaps = R.sweeps.flatMap((s) => s.points.map((p) => p.heap ?? 0));
    R.memory = { peakJsHeap: Math.max(heap?.used ?? 0, ...heaps) || null, jsHeapLimit: heap?.limit ?? null, rendererPeakRss: peakRss(session.pids) };
    if (session.pageErrors.length) errors.push(...session.pageErrors.map((e) => `page error: ${e}`));
  } finally {
    await session.close();
  }

  const midi = join(here, 'midi-latency.js');
  if (existsSync(midi)) {
    log('midi latency…');
    const r = /** @type {any} */ (await runNode(midi, [quick ? '2000' : '20000'], 60_000));
    const lastLine = r.out.trim().split('\n').pop() ?? '';
    try {
      if (r.code !== 0) throw new Error(`exit ${r.code}: ${r.err.trim().split('\n').slice(-3).join(' ')}`);
      R.midi = JSON.parse(lastLine);
    } catch (e) {
      errors.push(`bench/midi-latency.js: ${e.message}`);
    }
  }

  R.capacity = capacities(R.sweeps);
  R.ratios = ratios(R.capacity);
  R.pruning = pruningRows(R);
  R.counts = countRows(R);
  R.encoders = encoderRows(R.capacity);
  R.elapsedS = (Date.now() - t0) / 1000;

  const dir = join(here, 'results');
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'latest.json'), `${JSON.stringify(R, null, 1)}\n`);
  writeFileSync(join(dir, 'latest.md'), reportMarkdown(R));
  writeFileSync(join(dir, 'latest.svg'), chartSvg(R.sweeps, R.capacity));
  log(`\nwrote bench/results/latest.{json,md,svg} in ${R.elapsedS.toFixed(0)} s`);
  for (const c of R.capacity) log(`  ${c.label.padEnd(52)} ${c.usPerPathQuantum == null ? '–' : c.usPerPathQuantum.toFixed(2)} µs/path/quantum, ${c.pathsAtRealTime ?? '–'} paths at real time`);
  if (errors.length) {
    console.error(`\nbench: ${errors.length} error(s):`);
    for (const e of errors) console.error(`  ✗ ${e}`);
    return 1;
  }
  return 0;
}

main().then((code) => {
  clearTimeout(hard);
  process.exit(code);
}, (e) => {
  console.error(`bench failed: ${e && e.stack ? e.stack : e}`);
  process.exit(1);
});
