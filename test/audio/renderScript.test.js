import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encodeWav, decodeWav } from '../../src/io/wav.js';
import { packHrirSet } from '../../src/hrtf/packed.js';
import { sphericalHeadHrirs } from './helpers/hrirFixture.js';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const RATE = 48000;

function setup() {
  const dir = mkdtempSync(join(tmpdir(), 'walk-render-'));
  const click = new Float32Array(RATE);
  click[0] = 0.5;
  writeFileSync(join(dir, 'click.wav'), encodeWav([click], RATE, { format: 'float32' }));
  // Source 3.43 m to the listener's left: 480 samples of propagation.
  writeFileSync(join(dir, 'scene.json'), JSON.stringify([
    { type: 'room', width: 8, length: 8, height: 3, listenerStart: { x: 5, y: 4 } },
    { type: 'mono', name: 'c', position: { x: 5 - 3.43, y: 4, z: 1.6 }, gain: 1, file: 'click.wav' },
  ]));
  writeFileSync(join(dir, 'head.hrir'), packHrirSet(sphericalHeadHrirs(RATE)));
  writeFileSync(join(dir, 'walk.json'), JSON.stringify([{ t: 0, x: 5, y: 4, yaw: 90 }, { t: 0.2, x: 5, y: 4, yaw: 90 }]));
  return dir;
}

const render = (args) => spawnSync(process.execPath, [join(ROOT, 'scripts', 'render.js'), ...args], { encoding: 'utf8', timeout: 120_000 });

describe('scripts/render.js', () => {
  it('renders a walk to a stereo WAV and the AmbiX stream, decoding the audio from disk', () => {
    const dir = setup();
    try {
      const res = render(['--scene', join(dir, 'scene.json'), '--path', join(dir, 'walk.json'), '--out', join(dir, 'out.wav'),
        '--hrtf', join(dir, 'head.hrir'), '--order', '1', '--images', '0', '--nfc', 'off', '--decoder', 'vls', '--no-maxre',
        '--format', 'float32', '--hoa', join(dir, 'hoa.wav')]);
      expect(res.stderr).toBe('');
      expect(res.status).toBe(0);
      const wav = decodeWav(readFileSync(join(dir, 'out.wav')));
      expect(wav.sampleRate).toBe(RATE);
      expect(wav.channels.length).toBe(2);
      expect(wav.channels[0].length).toBe(0.2 * RATE);
      const [l, r] = wav.channels;
      const energy = (x) => x.reduce((s, v) => s + v * v, 0);
      // First order spreads a lot, but the near ear still wins clearly.
      expect(energy(l)).toBeGreaterThan(2 * energy(r));
      const first = l.findIndex((v) => Math.abs(v) > 1e-4);
      expect(first).toBeGreaterThanOrEqual(480);
      expect(first).toBeLessThan(480 + 64);
      const hoa = decodeWav(readFileSync(join(dir, 'hoa.wav')));
      expect(hoa.channels.length).toBe(4);
      const sum = (x) => x.reduce((s, v) => s + v, 0);
      // Left of the head: AmbiX Y = W; the click has amplitude 0.5 and travels 3.43 m (eq. 6, 1/r^1.4).
      expect(sum(hoa.channels[1]) / sum(hoa.channels[0])).toBeCloseTo(1, 4);
      expect(sum(hoa.channels[0])).toBeCloseTo(0.5 * 3.43 ** -1.4, 4);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('renders a static pose with --at and --duration', () => {
    const dir = setup();
    try {
      const res = render(['--scene', join(dir, 'scene.json'), '--at', '5,4', '--yaw', '270', '--duration', '0.1', '--out', join(dir, 'o.wav'),
        '--hrtf', join(dir, 'head.hrir'), '--order', '2', '--type', '2D', '--images', '1', '--nfc', 'off', '--rate', '44100']);
      expect(res.status).toBe(0);
      const wav = decodeWav(readFileSync(join(dir, 'o.wav')));
      expect(wav.sampleRate).toBe(44100);
      expect(wav.channels[0].length).toBe(4410);
      // Facing -y the source (at -x) is on the right.
      const energy = (x) => x.reduce((s, v) => s + v * v, 0);
      expect(energy(wav.channels[1])).toBeGreaterThan(3 * energy(wav.channels[0]));
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('explains bad command lines (exit 2) and bad files (exit 1)', () => {
    const dir = setup();
    try {
      let res = render(['--out', 'x.wav']);
      expect(res.status).toBe(2);
      expect(res.stderr).toMatch(/--scene FILE is required/);
      res = render(['--scene', join(dir, 'scene.json'), '--at', '5,4', '--path', 'p.json', '--out', 'x.wav']);
      expect(res.status).toBe(2);
      expect(res.stderr).toMatch(/either --path/);
      res = render(['--scene', join(dir, 'scene.json'), '--at', '5,nope', '--out', 'x.wav']);
      expect(res.stderr).toMatch(/--at must be X,Y/);
      res = render(['--scene', join(dir, 'scene.json'), '--at', '5,4', '--type', '2D', '--hoa', 'h.wav', '--out', 'x.wav']);
      expect(res.stderr).toMatch(/AmbiX, which exists for --type 3D only/);
      res = render(['--scene', join(dir, 'missing.json'), '--at', '5,4', '--out', 'x.wav']);
      expect(res.status).toBe(1);
      expect(res.stderr).toMatch(/cannot read the scene file .*no such file/);
      writeFileSync(join(dir, 'bad.json'), '[{"t": 0, "x": 1, "y": "a"}]');
      res = render(['--scene', join(dir, 'scene.json'), '--path', join(dir, 'bad.json'), '--out', join(dir, 'x.wav'), '--hrtf', join(dir, 'head.hrir')]);
      expect(res.status).toBe(1);
      expect(res.stderr).toMatch(/point 0: y must be a finite number/);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
