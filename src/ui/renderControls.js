// "Record walk" captures the listener's poses while playing; "Render WAV" renders the recorded walk
// (or the current pose held for the chosen duration) offline with the same engine, and downloads it.
import { renderWalk } from '../audio/renderWalk.js';
import { loadWorklets } from '../audio/worklets/loadWorklets.js';
import { makeRenderPlan } from '../plan/renderPlan.js';
import { encodeWav } from '../io/wav.js';

const RAD = 180 / Math.PI;

/**
 * Turns a pose into the renderer's timed-pose format (degrees).
 * @param {number} t s
 * @param {import('../acoustics/types.js').Pose} p
 */
export function timedPose(t, p) {
  return { t, x: p.x, y: p.y, z: p.z, yaw: p.yaw * RAD, pitch: p.pitch * RAD, roll: p.roll * RAD };
}

/** @param {any} app the App */
export function bindRenderControls(app) {
  const $ = app.$;
  const recordBtn = $('record-button');
  const renderBtn = $('render-button');
  const progress = $('render-progress');
  const durationEl = $('render-duration');
  /** @type {ReturnType<typeof timedPose>[]|null} */
  let recording = null;
  let recordStart = 0;
  /** @type {any} */
  let timer = 0;

  recordBtn.addEventListener('click', () => {
    if (recording) {
      clearInterval(timer);
      recordBtn.textContent = `Record walk (${recording.length ? recording[recording.length - 1].t.toFixed(1) : 0} s kept)`;
      recordBtn.setAttribute('aria-pressed', 'false');
      app.recordedWalk = recording;
      recording = null;
      return;
    }
    recording = [];
    recordStart = performance.now();
    recordBtn.textContent = 'Stop recording';
    recordBtn.setAttribute('aria-pressed', 'true');
    // 20 Hz is plenty: the renderer interpolates between points.
    timer = setInterval(() => recording.push(timedPose((performance.now() - recordStart) / 1000, app.headPose())), 50);
  });

  renderBtn.addEventListener('click', async () => {
    const session = app.session;
    if (!app.scene || !session.hrirSet) return;
    const live = await session.context();
    if (!live) return;
    renderBtn.disabled = true;
    progress.hidden = false;
    progress.value = 0;
    /** @type {any} */
    let poll = 0;
    try {
      const walk = app.recordedWalk?.length > 1 ? app.recordedWalk : null;
      const duration = walk ? walk[walk.length - 1].t : Math.max(1, Math.min(600, Number(durationEl.value) || 10));
      const poses = walk || [timedPose(0, app.headPose())];
      const plan = makeRenderPlan(app.scene, app.planSettings());
      /** @type {OfflineAudioContext|null} */
      let offline = null;
      const Tracked = class extends OfflineAudioContext {
        /** @param {any[]} args */
        constructor(...args) {
          // @ts-ignore -- forwards either constructor form unchanged
          super(...args);
          offline = this;
        }
      };
      poll = setInterval(() => { if (offline) progress.value = Math.min(1, offline.currentTime / duration); }, 100);
      const out = await renderWalk({
        OfflineAudioContext: Tracked, AudioWorkletNode: globalThis.AudioWorkletNode, sampleRate: live.sampleRate,
        plan, decoder: await session.decoderFor(app.settings), refRadius: session.hrirSet.radius, volume: session.volume,
        poses, duration, prepare: (ctx) => loadWorklets(ctx),
        loadBuffers: () => Promise.all(plan.buffers.map((b) => session.decode(live, b.url))),
      });
      const wav = encodeWav([out.left, out.right], out.sampleRate, { format: 'pcm24' });
      const a = app.doc.createElement('a');
      a.href = URL.createObjectURL(new Blob([/** @type {any} */ (wav)], { type: 'audio/wav' }));
      a.download = `walkthrough-${app.sceneLabel.replace(/\.json$/i, '').replace(/[^\w.-]+/g, '_')}.wav`;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
      progress.value = 1;
    } catch (e) {
      app.problems.show('The walk could not be rendered', [{ path: '', message: e.message, severity: 'error' }]);
    } finally {
      clearInterval(poll);
      renderBtn.disabled = false;
      setTimeout(() => { progress.hidden = true; }, 1500);
    }
  });
}
