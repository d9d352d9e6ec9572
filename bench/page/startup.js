// Time from "start" to first sound for a demo scene, stage by stage, the way the page's
// AudioSession does it: scene file, parse and plan, audio files, HRTF, decoder design, graph.
// "First sound" is the first 128-frame quantum rendered by the built graph (an offline context
// here: headless Chromium has no audio device to time a live one against).
import { parseScene } from '../../src/scene/parse.js';
import { makeRenderPlan } from '../../src/plan/renderPlan.js';
import { unpackHrirSet } from '../../src/hrtf/packed.js';
import { designDecoder } from '../../src/hrtf/design.js';
import { WalkEngine } from '../../src/audio/engine.js';
import { loadWorklets } from '../../src/audio/worklets/loadWorklets.js';
import { HRIR_URL } from './decoders.js';
import { sameCounts, RATE } from './oursCase.js';

// The page's defaults (src/ui/app.js).
export const APP_SETTINGS = Object.freeze({ type: '3D', order: 3, imageOrder: 1, nfc: true });

/** @param {string} url */
async function fetchOk(url) {
  const res = await fetch(url, { cache: 'no-store' });
  if (!res.ok) throw new Error(`cannot fetch ${url}: HTTP ${res.status}`);
  return res;
}

/**
 * @param {string} sceneUrl  e.g. /scenes/paper-fig2.json
 * @param {number} timeoutMs
 */
export async function startupTime(sceneUrl, timeoutMs) {
  const stages = {};
  const t0 = performance.now();
  let t = t0;
  const stage = (name) => { const now = performance.now(); stages[name] = now - t; t = now; };

  const text = await (await fetchOk(sceneUrl)).text();
  stage('fetchScene');
  const parsed = parseScene(text, { baseUrl: new URL(sceneUrl, location.href).href });
  if (!parsed.ok) throw new Error(`${sceneUrl}: ${parsed.problems.map((p) => `${p.path} ${p.message}`).join('; ')}`);
  const plan = makeRenderPlan(parsed.scene, APP_SETTINGS);
  stage('parseAndPlan');
  // Short: only the first quantum is timed; the rest would just add a render to wait for.
  const ctx = new OfflineAudioContext({ numberOfChannels: 2, length: 128 * 16, sampleRate: RATE });
  await loadWorklets(ctx);
  stage('worklets');
  const buffers = await Promise.all(plan.buffers.map(async (b) => ctx.decodeAudioData(await (await fetchOk(b.url)).arrayBuffer())));
  stage('fetchDecodeAudio');
  const hrirs = unpackHrirSet(new Uint8Array(await (await fetchOk(HRIR_URL)).arrayBuffer()), HRIR_URL);
  stage('hrtf');
  const decoder = designDecoder(hrirs, { type: APP_SETTINGS.type, order: APP_SETTINGS.order, method: 'magls', maxRE: false });
  stage('designDecoder');
  const engine = new WalkEngine(ctx, { plan, buffers, decoder, refRadius: hrirs.radius, AudioWorkletNode });
  engine.start(0);
  engine.tick(0);
  stage('buildGraph');
  const firstQuantum = new Promise((resolve) => {
    ctx.suspend(128 / RATE).then(() => { resolve(performance.now()); ctx.resume(); });
  });
  let timer;
  const rendering = ctx.startRendering();
  const timeout = new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`${sceneUrl}: no first quantum within ${timeoutMs / 1000} s`)), timeoutMs); });
  const firstAt = await Promise.race([firstQuantum, timeout]);
  stages.firstQuantum = /** @type {number} */ (firstAt) - t;
  const totalMs = /** @type {number} */ (firstAt) - t0;
  try {
    await Promise.race([rendering, timeout]);
  } finally {
    clearTimeout(timer);
  }
  const built = engine.nodeCounts();
  engine.dispose();
  return {
    scene: sceneUrl, settings: APP_SETTINGS, totalMs, stages,
    paths: plan.paths.length, planCounts: plan.counts, builtCounts: built, countsMatch: sameCounts(plan.counts, built),
  };
}
