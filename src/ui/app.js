// The page controller: owns the state (scene, settings, pose, HRTF) and wires controls, canvas,
// navigation and the audio session together. Failed loads never replace what is playing.
import { parseScene } from '../scene/parse.js';
import { makeRenderPlan } from '../plan/renderPlan.js';
import { computeFrame } from '../acoustics/frame.js';
import { RoomCanvas } from './roomCanvas.js';
import { ProblemsPanel } from './problemsPanel.js';
import { bindSettingsForm } from './settingsForm.js';
import { constrainPose, stepPose, wrapAngle } from './navigation.js';
import { BUNDLED_SCENES, BUNDLED_HRTFS } from './bundled.js';
import { splitDropped, matchDroppedFile } from './droppedFiles.js';
import { AudioSession } from './audioSession.js';
import { StatusLine } from './statusLine.js';
import { bindHeadTracker } from './trackerControls.js';
import { bindRenderControls } from './renderControls.js';
import { composeWithUi } from '../headtracker/orientation.js';
import { estimatePlanLoad } from './loadEstimate.js';
import { bindCanvasInput, bindWalkKeys } from './walkInput.js';

const DEG = Math.PI / 180;
/** Refuse graphs estimated above this many CPU cores: they cannot play and take seconds to build. */
const MAX_LOAD = 3;

/** @typedef {import('../acoustics/types.js').Pose} Pose */
/** @typedef {import('./settingsForm.js').UiSettings} UiSettings */

export class App {
  /** @param {Document} doc */
  constructor(doc) {
    this.doc = doc;
    const $ = (id) => /** @type {any} */ (doc.getElementById(id));
    this.$ = $;
    this.canvas = new RoomCanvas($('room'));
    this.problems = new ProblemsPanel($('problems'));
    this.status = new StatusLine($('status'));
    /** @type {import('../scene/types.js').Scene|null} */
    this.scene = null;
    this.sceneLabel = '';
    this.sceneUrl = '';
    /** @type {{label:string, url?:string, file?:File}|null} the HRTF in use */
    this.hrtfChoice = null;
    /** @type {import('../acoustics/types.js').RenderPlan|null} */
    this.plan = null;
    /** @type {import('../acoustics/types.js').FrameParams|undefined} */
    this.frame = undefined;
    /** @type {Pose} */
    this.pose = { x: 1, y: 1, z: 1.6, yaw: Math.PI / 2, pitch: 0, roll: 0 };
    /** Head offset from the sliders and the tracker, added to the walking direction. */
    this.head = { azimuth: 0, elevation: 0 };
    /** @type {Float64Array|null} tracker rotation (R_head, row-major) or null */
    this.trackerR = null;
    this.keys = { forward: 0, turn: 0 };
    this.allowOutside = false;
    this.hover = -1;
    this.dirty = true;
    this.session = new AudioSession();
    this.settingsForm = bindSettingsForm(doc, { type: '3D', order: 3, imageOrder: 1, nfc: true, decoder: 'magls', maxRE: false },
      (s) => this.applySettings(s));
    this.settings = this.settingsForm.read();
  }

  async start() {
    this.bindControls();
    bindCanvasInput(this);
    bindWalkKeys(this);
    bindHeadTracker(this);
    bindRenderControls(this);
    const params = new URLSearchParams(this.doc.defaultView?.location.search || '');
    const sceneUrl = params.get('scene');
    const hrtfUrl = params.get('hrtf');
    await this.loadHrtf(hrtfUrl ? { label: hrtfUrl, url: hrtfUrl } : BUNDLED_HRTFS[0]);
    await this.loadSceneUrl(sceneUrl || BUNDLED_SCENES[0].url, sceneUrl || BUNDLED_SCENES[0].label);
    this.loop();
  }

  // ---- scene -------------------------------------------------------------------------------

  /** @param {string} url @param {string} label */
  async loadSceneUrl(url, label) {
    const abs = new URL(url, this.doc.baseURI).href;
    let text;
    try {
      const res = await fetch(abs);
      if (!res.ok) throw new Error(`HTTP ${res.status}`);
      // Single-page servers answer unknown paths with their index page, status 200.
      if (/text\/html/i.test(res.headers.get('content-type') || '')) throw new Error('the server sent a web page, not a scene file: is the address right?');
      text = await res.text();
    } catch (e) {
      this.problems.show(`Could not load ${label}`, [{ path: '', message: `${abs}: ${e.message}`, severity: 'error' }]);
      return false;
    }
    return this.useSceneText(text, abs, label);
  }

  /**
   * @param {string} text
   * @param {string} baseUrl
   * @param {string} label
   * @param {(file: string) => string|null} [resolveFile] maps a scene `file` to a URL (dropped files)
   */
  async useSceneText(text, baseUrl, label, resolveFile) {
    const result = parseScene(text, { baseUrl });
    const keep = this.scene ? ' — the previous scene keeps playing' : '';
    if (!result.ok) {
      this.problems.show(`${label} was not loaded${keep}`, result.problems);
      return false;
    }
    const scene = result.scene;
    if (resolveFile) {
      const missing = [];
      scene.objects.forEach((o, i) => {
        const u = resolveFile(o.file);
        if (u) o.url = u; else missing.push({ path: `[${i + 1}].file`, message: `"${o.file}" was not among the files you chose`, severity: /** @type {'error'} */ ('error') });
      });
      if (missing.length) {
        this.problems.show(`${label} was not loaded${keep}`, missing);
        return false;
      }
    }
    let plan;
    let settings = this.settings;
    try {
      plan = makeRenderPlan(scene, this.planSettings(settings));
      // A scene too big for the current image order gets fewer reflections rather than a frozen page.
      while (this.overload(plan) && settings.imageOrder > 0) {
        settings = { ...settings, imageOrder: /** @type {0|1|2} */ (settings.imageOrder - 1) };
        plan = makeRenderPlan(scene, this.planSettings(settings));
      }
    } catch (e) {
      this.problems.show(`${label} could not be rendered${keep}`, [{ path: '', message: e.message, severity: 'error' }]);
      return false;
    }
    const heavy = this.overload(plan);
    if (heavy) {
      this.problems.show(`${label} was not loaded${keep}`, [{ path: '', message: heavy, severity: 'error' }]);
      return false;
    }
    const lowered = settings !== this.settings;
    try {
      await this.session.setScene(scene, settings);
    } catch (e) {
      this.problems.show(`${label}: its audio could not be loaded${keep}`, [{ path: '', message: e.message, severity: 'error' }]);
      return false;
    }
    const warnings = result.problems.filter((p) => p.severity === 'warning');
    if (lowered) {
      warnings.unshift({ path: '', severity: 'warning', message: `image-source order lowered to ${settings.imageOrder}: at order ${this.settings.imageOrder} this scene would need more than ${Math.round(100 * MAX_LOAD)} % of one CPU core` });
      this.settings = settings;
      this.settingsForm.write(settings);
    }
    if (warnings.length) this.problems.show(`${label} loaded with warnings`, warnings); else this.problems.hide();
    this.scene = scene;
    this.sceneLabel = label;
    this.sceneUrl = baseUrl;
    this.showSceneChoice(baseUrl, label);
    this.plan = plan;
    this.frame = undefined;
    const r = scene.room;
    this.pose = constrainPose({ x: r.listenerStart.x, y: r.listenerStart.y, z: r.listenerStart.z, yaw: r.listenerYaw * DEG, pitch: 0, roll: 0 }, r, this.allowOutside);
    this.dirty = true;
    return true;
  }

  /**
   * Keeps the scene dropdown truthful: the bundled entry, or a "custom" entry for anything else.
   * @param {string} url @param {string} label
   */
  showSceneChoice(url, label) {
    const sel = this.$('scene-select');
    const bundled = [...sel.options].find((o) => o.value && new URL(o.value, this.doc.baseURI).href === url);
    [...sel.options].filter((o) => o.dataset.custom).forEach((o) => o.remove());
    if (bundled) { sel.value = bundled.value; return; }
    const opt = new Option(`Custom: ${label}`, '');
    opt.dataset.custom = '1';
    sel.append(opt);
    sel.value = '';
  }

  /** @param {File[]} files */
  async loadSceneFiles(files) {
    const { json, audio } = splitDropped(files);
    if (json.length !== 1) {
      this.problems.show('Choose one scene JSON file (with its audio files)', [{ path: '', message: `got ${json.length} JSON files`, severity: 'error' }]);
      return false;
    }
    const urls = new Map();
    const resolveFile = (file) => {
      const f = matchDroppedFile(file, audio);
      if (!f) return null;
      if (!urls.has(f)) urls.set(f, URL.createObjectURL(/** @type {File} */ (f)));
      return urls.get(f);
    };
    return this.useSceneText(await json[0].text(), this.doc.baseURI, json[0].name, resolveFile);
  }

  // ---- HRTF --------------------------------------------------------------------------------

  /** @param {{label:string, url?:string, file?:File}} which */
  async loadHrtf(which) {
    const info = this.$('hrtf-info');
    info.textContent = `Loading ${which.label}…`;
    const res = await this.session.setHrtf(which);
    if (!res.ok) {
      const kept = this.session.hrtfMeta ? ` — still using ${this.session.hrtfMeta.title || 'the previous set'}` : '';
      this.problems.show(`HRTF ${which.label} was not loaded${kept}`, [{ path: '', message: /** @type {any} */ (res).error, severity: 'error' }]);
      info.textContent = this.describeHrtf();
      return false;
    }
    info.textContent = this.describeHrtf();
    this.hrtfChoice = which;
    this.showHrtfChoice(which);
    this.dirty = true;
    return true;
  }

  /**
   * The HRTF dropdown names what is loaded: a bundled entry, or "Custom: file name".
   * @param {{label:string, url?:string, file?:File}} which
   */
  showHrtfChoice(which) {
    const sel = this.$('hrtf-select');
    [...sel.options].filter((o) => o.dataset.custom).forEach((o) => o.remove());
    const bundled = BUNDLED_HRTFS.find((h) => h.url === which.url);
    if (bundled) { sel.value = bundled.id; return; }
    const opt = new Option(`Custom: ${which.label}`, '');
    opt.dataset.custom = '1';
    sel.append(opt);
    sel.value = '';
  }

  describeHrtf() {
    const m = this.session.hrtfMeta;
    if (!m) return 'No HRTF loaded.';
    return `${m.title || m.source}${m.license ? ` — licence: ${m.license}` : ''}`;
  }

  // ---- settings ----------------------------------------------------------------------------

  /** @param {UiSettings} [s] */
  planSettings(s = this.settings) {
    return { type: s.type, order: s.order, imageOrder: s.imageOrder, nfc: s.nfc };
  }

  /**
   * Why a plan is too heavy to build (empty when it is not): a graph that needs several cores
   * would only stutter, and building tens of thousands of nodes would freeze the page.
   * @param {import('../acoustics/types.js').RenderPlan} plan
   */
  overload(plan) {
    const rate = this.session.ctx?.sampleRate || 48000;
    const est = estimatePlanLoad(plan, rate);
    if (est == null || est <= MAX_LOAD) return '';
    const s = plan.settings;
    return `${plan.paths.length} paths at ${s.type} order ${s.order} with image order ${s.imageOrder} would need about `
      + `${Math.round(100 * est)} % of one CPU core (benchmark estimate); real time needs well under 100 %. `
      + 'Lower the image-source order or the Ambisonics order, or turn NFC off.';
  }

  /** @param {UiSettings} s */
  async applySettings(s) {
    if (this.scene) {
      const refuse = (message) => {
        this.problems.show('These settings were not applied — the previous ones keep playing', [{ path: '', message, severity: 'error' }]);
        this.settingsForm.write(this.settings);
      };
      let plan;
      try {
        plan = makeRenderPlan(this.scene, this.planSettings(s));
      } catch (e) {
        refuse(e.message);
        return;
      }
      const heavy = this.overload(plan);
      if (heavy) { refuse(heavy); return; }
      this.plan = plan;
      this.frame = undefined;
    }
    this.settings = s;
    await this.session.setSettings(s);
    this.dirty = true;
  }

  // ---- pose --------------------------------------------------------------------------------

  /** The pose the audio hears: walking direction plus slider/tracker head offsets. */
  headPose() {
    const p = this.pose;
    return {
      ...p,
      yaw: wrapAngle(p.yaw + this.head.azimuth * DEG),
      pitch: -this.head.elevation * DEG, // sliders say "up positive"; our pitch is nose-down positive
      roll: 0,
    };
  }

  /** @param {Partial<Pose>} change */
  movePose(change) {
    if (!this.scene) return;
    this.pose = constrainPose({ ...this.pose, ...change }, this.scene.room, this.allowOutside);
    this.dirty = true;
  }

  // ---- controls ----------------------------------------------------------------------------

  bindControls() {
    const $ = this.$;
    const sceneSel = $('scene-select');
    for (const s of BUNDLED_SCENES) sceneSel.append(new Option(s.label, s.url));
    sceneSel.addEventListener('change', async () => {
      if (!sceneSel.value) return;
      const ok = await this.loadSceneUrl(sceneSel.value, sceneSel.selectedOptions[0].textContent);
      if (!ok && this.scene) this.showSceneChoice(this.sceneUrl, this.sceneLabel);
    });
    $('scene-file').addEventListener('change', (e) => { const f = [...e.target.files]; if (f.length) this.loadSceneFiles(f); e.target.value = ''; });
    const hrtfSel = $('hrtf-select');
    for (const h of BUNDLED_HRTFS) hrtfSel.append(new Option(h.label, h.id));
    hrtfSel.addEventListener('change', async () => {
      const which = BUNDLED_HRTFS.find((h) => h.id === hrtfSel.value);
      if (which && !(await this.loadHrtf(which)) && this.hrtfChoice) this.showHrtfChoice(this.hrtfChoice);
    });
    $('hrtf-file').addEventListener('change', (e) => { const f = e.target.files[0]; if (f) this.loadHrtf({ label: f.name, file: f }); e.target.value = ''; });

    // One URL field for both: a SOFA file by its extension, anything else as a scene.
    $('url-form').addEventListener('submit', (e) => {
      e.preventDefault();
      const url = $('url-input').value.trim();
      if (!url) return;
      if (/\.sofa(\?|#|$)/i.test(url)) this.loadHrtf({ label: url.split('/').pop() || url, url });
      else this.loadSceneUrl(url, url.split('/').pop() || url);
    });

    const play = $('play-button');
    play.addEventListener('click', async () => {
      const playing = await this.session.toggle();
      play.textContent = playing ? 'Pause' : 'Start';
      play.setAttribute('aria-pressed', String(playing));
      this.dirty = true;
    });
    const vol = $('volume');
    vol.addEventListener('input', () => this.session.setVolume(Number(vol.value)));
    this.session.setVolume(Number(vol.value));
    for (const [id, key] of [['azimuth', 'azimuth'], ['elevation', 'elevation']]) {
      const el = $(id);
      const out = $(`${id}-out`);
      el.addEventListener('input', () => { this.head[key] = Number(el.value); out.textContent = `${el.value}°`; this.dirty = true; });
    }
    $('outside-check').addEventListener('change', (e) => { this.allowOutside = e.target.checked; this.movePose({}); });

    // Drag and drop anywhere: a scene JSON with its audio, or a SOFA file.
    const body = this.doc.body;
    body.addEventListener('dragover', (e) => e.preventDefault());
    body.addEventListener('drop', (e) => {
      e.preventDefault();
      const files = [...(e.dataTransfer?.files || [])];
      const sofa = files.find((f) => /\.sofa$/i.test(f.name));
      if (sofa) this.loadHrtf({ label: sofa.name, file: sofa });
      else if (files.length) this.loadSceneFiles(files);
    });
  }

  // ---- frame loop --------------------------------------------------------------------------

  canvasModel() {
    const plan = this.plan;
    const frame = this.frame;
    const speakers = plan ? plan.speakers.map((s) => ({ name: s.name, position: s.position, facing: s.facing, isArray: s.id.includes('.s') })) : [];
    const images = [];
    if (plan && frame) {
      plan.paths.forEach((p, i) => { if (p.order > 0) images.push({ x: p.position.x, y: p.position.y, gain: frame.gain[i] }); });
    }
    return { room: this.scene?.room || { width: 1, length: 1, height: 1 }, speakers, images, pose: this.headPose(), hover: this.hover };
  }

  loop() {
    const win = this.doc.defaultView;
    let last = win.performance.now();
    const tick = (now) => {
      const dt = Math.min(0.1, (now - last) / 1000);
      last = now;
      if ((this.keys.forward || this.keys.turn) && this.scene) {
        this.pose = constrainPose(stepPose(this.pose, this.keys, dt), this.scene.room, this.allowOutside);
        this.dirty = true;
      }
      if (this.dirty && this.plan) {
        const pose = this.headPose();
        this.frame = computeFrame(this.plan, pose, this.frame);
        // A tracker turns the head relative to the walking direction, without Euler angles.
        this.session.setPose(pose, this.trackerR ? composeWithUi(pose.yaw, pose.pitch, this.trackerR) : null);
        this.canvas.draw(this.canvasModel());
        this.dirty = false;
      }
      this.session.tick();
      this.status.update(this);
      win.requestAnimationFrame(tick);
    };
    win.requestAnimationFrame(tick);
  }
}
