#!/usr/bin/env node
// Renders a walk through a scene to a binaural WAV file offline, with the same engine the page
// runs (node-web-audio-api's OfflineAudioContext), and optionally the head-relative Ambisonics
// stream as an AmbiX file. Exit status: 0 written, 1 the render failed, 2 the command line is wrong.

import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { resolve, dirname, join } from 'node:path';
import { OfflineAudioContext, AudioWorkletNode } from 'node-web-audio-api';
import { parseScene } from '../src/scene/parse.js';
import { formatProblem } from '../src/scene/format.js';
import { makeRenderPlan } from '../src/plan/renderPlan.js';
import { loadHrtfFromBytes } from '../src/hrtf/loadHrtf.js';
import { designDecoder } from '../src/hrtf/design.js';
import { renderWalk } from '../src/audio/renderWalk.js';
import { loadWorklets } from '../src/audio/worklets/loadWorklets.js';
import { encodeWavReport } from '../src/io/wav.js';

const USAGE = `usage: npm run render -- --scene FILE (--path PATH.json | --at X,Y[,Z] [--yaw D] [--pitch D] [--roll D])
                        --out WALK.wav [options]

  --path PATH.json   listener walk: [{"t": s, "x", "y", "z", "yaw", "pitch", "roll"}, ...]
                     (metres, degrees; linear in between, yaw the short way round)
  --at X,Y[,Z]       a static listener instead (z defaults to the scene's ear height)
  --duration S       seconds to render (default: the walk's last t; 10 s for --at)
  --type 3D|2D|mixed Ambisonics type (default 3D)     --order N        (default 3)
  --images 0|1|2     image-source order (default 1)   --nfc on|off     (default on)
  --hrtf FILE        SOFA or packed .hrir (default public/hrtf/FHK_HRIR_L2354.hrir)
  --decoder vls|magls  binaural decoder design (default magls)  --maxre  max-rE weights above the cut-on (default off, as in the page)
  --rate HZ          output sample rate (default 48000)
  --volume V         linear master gain (default 1)
  --format pcm16|pcm24|float32  (default pcm24)
  --hoa FILE         also write the head-relative Ambisonics stream, AmbiX (ACN/SN3D), 3D only`;

const HERE = dirname(fileURLToPath(import.meta.url));
const DEFAULT_HRTF = join(HERE, '..', 'public', 'hrtf', 'FHK_HRIR_L2354.hrir');

class UsageError extends Error {}

/**
 * @param {string[]} argv
 * @returns {Record<string, string|boolean>}
 */
function parseArgs(argv) {
  const valued = new Set(['scene', 'path', 'at', 'yaw', 'pitch', 'roll', 'duration', 'type', 'order', 'images', 'nfc',
    'hrtf', 'decoder', 'rate', 'volume', 'format', 'out', 'hoa']);
  /** @type {Record<string, string|boolean>} */
  const args = {};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '-h' || a === '--help') { args.help = true; continue; }
    if (a === '--maxre') { args.maxre = true; continue; }
    if (a === '--no-maxre') { args.maxre = false; continue; }
    const m = /^--([a-z]+)(?:=(.*))?$/.exec(a);
    if (!m || !valued.has(m[1])) throw new UsageError(`unknown argument ${a}`);
    const value = m[2] ?? argv[++i];
    if (value === undefined || (m[2] === undefined && value.startsWith('--'))) throw new UsageError(`--${m[1]} needs a value`);
    args[m[1]] = value;
  }
  return args;
}

/**
 * @param {string|boolean|undefined} v
 * @param {string} name
 * @param {number} fallback
 * @param {(x:number) => boolean} ok
 * @param {string} what
 */
function numberArg(v, name, fallback, ok, what) {
  if (v === undefined) return fallback;
  const x = Number(v);
  if (typeof v !== 'string' || v.trim() === '' || !Number.isFinite(x) || !ok(x)) throw new UsageError(`--${name} must be ${what}, got ${JSON.stringify(v)}`);
  return x;
}

/**
 * @param {string} file
 * @param {string} what
 */
function readOrFail(file, what) {
  try {
    return readFileSync(file);
  } catch (e) {
    throw new Error(`cannot read the ${what} ${file}: ${e && e.code === 'ENOENT' ? 'no such file' : e.message}`);
  }
}

/** @param {Record<string, string|boolean>} args */
async function run(args) {
  if (typeof args.scene !== 'string') throw new UsageError('--scene FILE is required');
  if (typeof args.out !== 'string') throw new UsageError('--out FILE.wav is required');
  if ((args.path === undefined) === (args.at === undefined)) throw new UsageError('give either --path PATH.json or --at X,Y[,Z]');

  const type = /** @type {any} */ (args.type ?? '3D');
  if (!['3D', '2D', 'mixed'].includes(type)) throw new UsageError(`--type must be 3D, 2D or mixed, got ${JSON.stringify(type)}`);
  const order = numberArg(args.order, 'order', 3, Number.isInteger, 'an integer');
  const imageOrder = /** @type {0|1|2} */ (numberArg(args.images, 'images', 1, (x) => [0, 1, 2].includes(x), '0, 1 or 2'));
  if (args.nfc !== undefined && args.nfc !== 'on' && args.nfc !== 'off') throw new UsageError(`--nfc must be on or off, got ${JSON.stringify(args.nfc)}`);
  const nfc = args.nfc !== 'off';
  const rate = numberArg(args.rate, 'rate', 48000, (x) => Number.isInteger(x) && x >= 8000 && x <= 384000, 'an integer sample rate 8000..384000');
  const volume = numberArg(args.volume, 'volume', 1, (x) => x >= 0, 'a number >= 0');
  const method = /** @type {'vls'|'magls'} */ (args.decoder ?? 'magls');
  if (method !== 'vls' && method !== 'magls') throw new UsageError(`--decoder must be vls or magls, got ${JSON.stringify(method)}`);
  const format = /** @type {any} */ (args.format ?? 'pcm24');
  if (!['pcm16', 'pcm24', 'float32'].includes(format)) throw new UsageError(`--format must be pcm16, pcm24 or float32, got ${JSON.stringify(format)}`);
  if (args.hoa !== undefined && type !== '3D') throw new UsageError('--hoa writes AmbiX, which exists for --type 3D only');

  const scenePath = resolve(args.scene);
  const parsed = parseScene(readOrFail(scenePath, 'scene file').toString('utf8'), { baseUrl: pathToFileURL(scenePath).href });
  for (const p of parsed.problems) process.stderr.write(formatProblem(p, args.scene) + '\n');
  if (!parsed.ok) throw new Error(`${args.scene} is not a valid scene`);
  const scene = parsed.scene;
  const plan = makeRenderPlan(scene, { type, order, imageOrder, nfc });

  let poses;
  let duration = args.duration === undefined ? undefined : numberArg(args.duration, 'duration', 0, (x) => x > 0, 'a positive number of seconds');
  if (typeof args.path === 'string') {
    let json;
    try {
      json = JSON.parse(readOrFail(resolve(args.path), 'listener path').toString('utf8'));
    } catch (e) {
      throw new Error(`${args.path}: ${e.message}`);
    }
    poses = Array.isArray(json) ? json : json && json.poses;
  } else {
    const xyz = String(args.at).split(',').map((s) => Number(s));
    if (xyz.length < 2 || xyz.length > 3 || xyz.some((v) => !Number.isFinite(v))) throw new UsageError(`--at must be X,Y or X,Y,Z in metres, got ${JSON.stringify(args.at)}`);
    const angle = (name, fallback) => numberArg(args[name], name, fallback, () => true, 'a number of degrees');
    poses = [{ t: 0, x: xyz[0], y: xyz[1], z: xyz[2] ?? scene.room.listenerStart.z, yaw: angle('yaw', scene.room.listenerYaw), pitch: angle('pitch', 0), roll: angle('roll', 0) }];
    duration ??= 10;
  }

  const hrtfPath = typeof args.hrtf === 'string' ? resolve(args.hrtf) : DEFAULT_HRTF;
  const loaded = await loadHrtfFromBytes(new Uint8Array(readOrFail(hrtfPath, 'HRTF file')), hrtfPath);
  if ('error' in loaded) throw new Error(loaded.error.message);
  const decoder = designDecoder(loaded.hrirSet, { type, order, method, maxRE: Boolean(args.maxre) });

  const needsNfc = plan.paths.some((p) => p.nfc);
  if (needsNfc) {
    const n = plan.paths.filter((p) => p.nfc).length;
    process.stderr.write(`note: ${n} path(s) with NFC; node-web-audio-api runs AudioWorklets slowly (seconds per path and rendered second); --nfc off skips them\n`);
  }
  const result = await renderWalk({
    OfflineAudioContext, AudioWorkletNode, sampleRate: rate, plan, decoder, poses, duration, volume,
    refRadius: loaded.hrirSet.radius > 0 ? loaded.hrirSet.radius : 1,
    hoa: args.hoa !== undefined,
    prepare: needsNfc ? loadWorklets : undefined,
    loadBuffers: (ctx) => Promise.all(plan.buffers.map(async (b) => {
      const url = new URL(b.url);
      if (url.protocol !== 'file:') throw new Error(`${b.url}: only local audio files can be rendered offline`);
      const bytes = readOrFail(fileURLToPath(url), 'audio file');
      try {
        return await ctx.decodeAudioData(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
      } catch (e) {
        throw new Error(`cannot decode ${fileURLToPath(url)}: ${e && e.message}`);
      }
    })),
  });

  const write = (file, channels) => {
    const report = encodeWavReport(channels, rate, { format });
    writeFileSync(file, report.bytes);
    if (report.clipped > 0) process.stderr.write(`warning: ${report.clipped} samples clipped in ${file}; try --volume or --format float32\n`);
  };
  for (const note of result.notes) process.stderr.write(`note: ${note}\n`);
  write(args.out, [result.left, result.right]);
  if (typeof args.hoa === 'string' && result.hoa) write(args.hoa, result.hoa);
  const seconds = (result.left.length / rate).toFixed(2);
  process.stdout.write(`wrote ${args.out}: ${seconds} s, ${rate} Hz, ${type} order ${order}, image order ${imageOrder}, `
    + `${plan.paths.length} paths, ${result.nodeCounts.total} nodes${args.hoa ? `; ${args.hoa}: ${result.hoa.length} AmbiX channels` : ''}\n`);
}

async function main() {
  let args;
  try {
    args = parseArgs(process.argv.slice(2));
    if (args.help) { process.stdout.write(USAGE + '\n'); return 0; }
    await run(args);
    return 0;
  } catch (e) {
    if (e instanceof UsageError) {
      process.stderr.write(`render: ${e.message}\n\n${USAGE}\n`);
      return 2;
    }
    process.stderr.write(`render: ${e && e.message ? e.message : String(e)}\n`);
    return 1;
  }
}

process.exitCode = await main();
