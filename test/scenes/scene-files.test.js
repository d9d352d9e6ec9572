import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync, statSync, existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { OfflineAudioContext } from 'node-web-audio-api';
import { parseScene } from '../../src/scene/parse.js';
import { oggDecodedFrames } from '../../src/io/ogg-length.js';

const SCENES = new URL('../../scenes/', import.meta.url);
const SCENE_NAMES = ['paper-fig2', 'ensemble-hall', 'large-32'];
const readScene = (name) => JSON.parse(readFileSync(new URL(`${name}.json`, SCENES), 'utf8'));
const LOOP_FRAMES = 8 * 48000; // 4 bars of 4/4 at 120 BPM

const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
const isPoint = (p, needZ) => p !== null && typeof p === 'object' && isNum(p.x) && isNum(p.y) && (needZ ? isNum(p.z) : p.z === undefined || isNum(p.z));

// The shape the brief and design.md §5 give, checked independently of src/scene/.
function shapeProblems(scene) {
  const problems = [];
  const bad = (i, what) => problems.push(`[${i}] ${what}`);
  if (!Array.isArray(scene)) return ['not an array'];
  const rooms = scene.filter((o) => o.type === 'room');
  if (rooms.length !== 1) problems.push(`${rooms.length} room objects`);
  const names = new Set();
  scene.forEach((o, i) => {
    if (o.type === 'room') {
      for (const k of ['width', 'length', 'height']) if (!(isNum(o[k]) && o[k] > 0)) bad(i, `room.${k}`);
      if (!isPoint(o.listenerStart, false)) bad(i, 'listenerStart');
      else if (o.listenerStart.x < 0 || o.listenerStart.x > o.width || o.listenerStart.y < 0 || o.listenerStart.y > o.length) bad(i, 'listener outside');
      return;
    }
    if (typeof o.name !== 'string' || o.name === '' || names.has(o.name)) bad(i, `name ${o.name}`);
    names.add(o.name);
    if (typeof o.file !== 'string' || !o.file.startsWith('sounds/')) bad(i, 'file');
    if (o.gain !== undefined && !(isNum(o.gain) && o.gain >= 0)) bad(i, 'gain');
    if (o.directivity !== undefined && !(isNum(o.directivity) && o.directivity >= 0 && o.directivity <= 1)) bad(i, 'directivity');
    if (o.distGain !== undefined && !(isNum(o.distGain.a) && o.distGain.a > 0 && isNum(o.distGain.g0) && o.distGain.g0 >= 0)) bad(i, 'distGain');
    if (o.type === 'mono') {
      if (!isPoint(o.position, true)) bad(i, 'position');
      if (o.NFC !== undefined && o.NFC !== 0 && o.NFC !== 1) bad(i, 'NFC');
      if (o.orientation !== undefined && !(isNum(o.orientation.azim) && isNum(o.orientation.elev))) bad(i, 'orientation');
    } else if (o.type === 'fourChannelArray') {
      if (!isPoint(o.center, false)) bad(i, 'center');
      if (!(isNum(o.centerDistance) && o.centerDistance > 0)) bad(i, 'centerDistance');
      const m = o.channelMapping;
      const chans = [1, 2, 3, 4].map((k) => m?.[`speaker${k}`]);
      if (chans.some((c) => ![1, 2, 3, 4].includes(c)) || new Set(chans).size !== 4 || Object.keys(m).length !== 4) bad(i, 'channelMapping');
      if (o.orientation !== undefined && !isNum(o.orientation.azim)) bad(i, 'orientation.azim');
    } else {
      bad(i, `type ${o.type}`);
    }
  });
  return problems;
}

// node-web-audio-api 1.0.9 returns a few hundred frames past the end an Ogg file declares
// (src/io/ogg-length.js): `frames` is the declared length, which is what a loop must use.
async function decode(file) {
  const bytes = readFileSync(new URL(file, SCENES));
  const ctx = new OfflineAudioContext(1, 1, 48000);
  const buffer = await ctx.decodeAudioData(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  return { buffer, frames: oggDecodedFrames(new Uint8Array(bytes), 48000) };
}

function levels({ buffer, frames }) {
  const out = [];
  for (let c = 0; c < buffer.numberOfChannels; c++) {
    const x = buffer.getChannelData(c).subarray(0, frames);
    let peak = 0;
    let e = 0;
    for (const v of x) { peak = Math.max(peak, Math.abs(v)); e += v * v; }
    out.push({ peak, rms: Math.sqrt(e / x.length) });
  }
  return out;
}

describe.each(SCENE_NAMES)('scenes/%s.json', (name) => {
  const scene = readScene(name);

  it('has the scene-file shape', () => {
    expect(shapeProblems(scene)).toEqual([]);
  });

  it('is accepted by parseScene with zero problems', () => {
    const text = readFileSync(new URL(`${name}.json`, SCENES), 'utf8');
    const result = parseScene(text, { baseUrl: `http://localhost/scenes/${name}.json` });
    expect(result.problems).toEqual([]);
    expect(result.ok).toBe(true);
  });

  it('every referenced file exists, decodes with the right channel count, is not silent or clipped', async () => {
    for (const obj of scene.filter((o) => o.type !== 'room')) {
      expect(existsSync(new URL(obj.file, SCENES)), obj.file).toBe(true);
      const decoded = await decode(obj.file);
      expect(decoded.buffer.numberOfChannels, obj.file).toBe(obj.type === 'mono' ? 1 : 4);
      expect(decoded.frames, obj.file).toBe(LOOP_FRAMES);
      expect(decoded.buffer.length, obj.file).toBeGreaterThanOrEqual(LOOP_FRAMES);
      for (const { peak, rms } of levels(decoded)) {
        expect(rms, obj.file).toBeGreaterThan(0.01); // above -40 dBFS
        expect(peak, obj.file).toBeLessThan(0.99);
      }
    }
  });
});

describe('scene contents', () => {
  it('paper-fig2 keeps the numbers of the paper\'s Fig. 2', () => {
    const [room, noise, oktava] = readScene('paper-fig2');
    expect(room).toMatchObject({ type: 'room', width: 4.5, length: 5.5, height: 4, listenerStart: { x: 2, y: 1 } });
    expect(noise).toMatchObject({
      type: 'mono', name: 'Noise', position: { x: 1, y: 1, z: 1 }, gain: 0.8, NFC: 1,
      orientation: { azim: 90, elev: -45 }, distGain: { a: 1.4, g0: 1 },
    });
    expect(oktava).toMatchObject({
      type: 'fourChannelArray', name: 'Oktava', center: { x: 4, y: 4 }, centerDistance: 0.5, directivity: 0.5,
      channelMapping: { speaker1: 1, speaker2: 2, speaker3: 3, speaker4: 4 },
    });
  });

  it('ensemble-hall: 4-6 distinct mono sources, some with NFC, directivities and orientations varied, 1-2 arrays', () => {
    const scene = readScene('ensemble-hall');
    const monos = scene.filter((o) => o.type === 'mono');
    expect(monos.length).toBeGreaterThanOrEqual(4);
    expect(monos.length).toBeLessThanOrEqual(6);
    expect(new Set(monos.map((m) => m.file)).size).toBe(monos.length);
    expect(monos.some((m) => m.NFC === 1) && monos.some((m) => m.NFC === 0)).toBe(true);
    expect(new Set(monos.map((m) => m.directivity)).size).toBeGreaterThan(2);
    expect(new Set(monos.map((m) => m.orientation.azim)).size).toBeGreaterThan(2);
    const arrays = scene.filter((o) => o.type === 'fourChannelArray');
    expect(arrays.length).toBeGreaterThanOrEqual(1);
    expect(arrays.length).toBeLessThanOrEqual(2);
  });

  it('large-32 has at least 30 mono objects inside the room', () => {
    const scene = readScene('large-32');
    const room = scene.find((o) => o.type === 'room');
    const monos = scene.filter((o) => o.type === 'mono');
    expect(monos.length).toBeGreaterThanOrEqual(30);
    for (const m of monos) {
      expect(m.position.x).toBeGreaterThan(0); expect(m.position.x).toBeLessThan(room.width);
      expect(m.position.y).toBeGreaterThan(0); expect(m.position.y).toBeLessThan(room.length);
      expect(m.position.z).toBeGreaterThan(0); expect(m.position.z).toBeLessThan(room.height);
    }
  });

  it('array recordings obey the cardioid law: the capsule facing the stage is the loudest', async () => {
    // Stage: the hall's mono sources, all at larger y than both arrays. Speaker k faces azimuth
    // rotation + 90(k-1); the one whose axis points most along +y must carry the most energy, and
    // the one facing most along -y the least, through the file's channelMapping.
    const scene = readScene('ensemble-hall');
    for (const arr of scene.filter((o) => o.type === 'fourChannelArray')) {
      const rotation = arr.orientation?.azim ?? 0;
      const towardsStage = [1, 2, 3, 4].map((k) => Math.sin((rotation + 90 * (k - 1)) * Math.PI / 180));
      const rms = levels(await decode(arr.file)).map((l) => l.rms);
      const speakerRms = [1, 2, 3, 4].map((k) => rms[arr.channelMapping[`speaker${k}`] - 1]);
      const order = (v) => [0, 1, 2, 3].sort((a, b) => v[a] - v[b]);
      expect(order(speakerRms)[3], arr.name).toBe(order(towardsStage)[3]);
      expect(order(speakerRms)[0], arr.name).toBe(order(towardsStage)[0]);
    }
  });
});

describe('scenes/sounds', () => {
  it('stays under 5 MB in total', () => {
    const dir = fileURLToPath(new URL('sounds/', SCENES));
    const total = readdirSync(dir).reduce((sum, f) => sum + statSync(`${dir}/${f}`).size, 0);
    expect(total).toBeLessThan(5 * 1024 * 1024);
  });
});
