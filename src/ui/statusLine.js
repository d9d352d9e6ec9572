// One status line: audio state, rate, load, graph size, settings. Updated at most 4 times a second
// and always the same number of lines, so the page does not shift while playing.
import { estimatePlanLoad } from './loadEstimate.js';

export class StatusLine {
  /** @param {HTMLElement} el */
  constructor(el) {
    this.el = el;
    this.last = 0;
    this.text = '';
    this.notesKey = '';
  }

  /** @param {any} app the App (duck-typed to keep this module free of the controller) */
  update(app) {
    const now = globalThis.performance?.now() ?? Date.now();
    if (now - this.last < 250) return;
    this.last = now;
    const s = app.session.status();
    const plan = app.plan;
    const p = app.headPose();
    const audio = s.error ? `audio unavailable: ${s.error}` : `audio ${s.state}${s.sampleRate ? ` @ ${s.sampleRate} Hz` : ''}`;
    const est = plan && s.sampleRate ? estimatePlanLoad(plan, s.sampleRate) : null;
    const load = s.load != null ? `, load ${(100 * s.load).toFixed(0)} %`
      : est != null ? `, load ≈ ${(100 * est).toFixed(0)} % of a core (benchmark estimate)` : '';
    const underruns = s.underruns != null ? `, underruns ${s.underruns}` : '';
    const graph = plan ? `${plan.speakers.length} speakers, ${plan.paths.length} paths, ${s.nodes ?? plan.counts.total} nodes` : 'no scene';
    const set = app.settings;
    const line1 = `${audio}${load}${underruns} — ${graph}`;
    const line2 = `${set.type} N=${set.order}, images ${set.imageOrder}, ${set.decoder}${set.maxRE ? ' max-rE' : ''}${set.nfc ? ', NFC' : ''} — listener (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) m, heading ${(p.yaw * 180 / Math.PI).toFixed(0)}°`;
    const text = `${line1}\n${line2}`;
    if (text !== this.text) { this.text = text; this.el.textContent = text; }
    this.showNotes(app);
  }

  /**
   * What the renderer clamped or simplified (the plan's notes, then the engine's), as plain text.
   * @param {any} app
   */
  showNotes(app) {
    const doc = this.el.ownerDocument;
    const box = doc.getElementById('notes');
    if (!box) return;
    const notes = [...(app.plan?.notes ?? []), ...app.session.notes()];
    const key = notes.join('\n');
    if (key === this.notesKey) return;
    this.notesKey = key;
    box.hidden = notes.length === 0;
    doc.getElementById('notes-summary').textContent = `Renderer notes (${notes.length}): what was clamped or simplified`;
    doc.getElementById('notes-list').replaceChildren(...notes.map((n) => {
      const li = doc.createElement('li');
      li.textContent = n;
      return li;
    }));
  }
}
