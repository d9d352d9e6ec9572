// CPU time of Chromium's audio render threads, read from Linux's per-thread scheduler statistics
// (/proc/<pid>/task/<tid>/schedstat: nanoseconds on a CPU). Wall time on this shared machine swings
// up to 2× with the other users' load; the time the render thread itself ran does not.
import { readFileSync, readdirSync } from 'node:fs';

const AUDIO_THREAD = /audio|worklet/i;

/** @param {string} path */
function read(path) {
  try { return readFileSync(path, 'utf8'); } catch { return null; }
}

/** @returns {Map<number, number>} pid -> parent pid */
function parents() {
  const out = new Map();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    const stat = read(`/proc/${d}/stat`);
    if (!stat) continue;
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    out.set(Number(d), Number(fields[1]));
  }
  return out;
}

/** Renderer processes started (through Playwright) by this Node process. */
export function rendererPids() {
  const par = parents();
  const mine = (pid) => {
    for (let p = pid, n = 0; p > 1 && n < 64; p = par.get(p) ?? 0, n++) if (p === process.pid) return true;
    return false;
  };
  return [...par.keys()].filter((pid) => pid !== process.pid && mine(pid)
    && (read(`/proc/${pid}/cmdline`) ?? '').includes('--type=renderer'));
}

export function available() {
  return process.platform === 'linux' && read('/proc/self/schedstat') !== null;
}

/**
 * @param {number[]} pids
 * @returns {Map<string, number>} `${pid}/${tid}` -> ns, audio threads only
 */
export function snapshot(pids) {
  const out = new Map();
  for (const pid of pids) {
    let tids = [];
    try { tids = readdirSync(`/proc/${pid}/task`); } catch { continue; }
    for (const tid of tids) {
      const comm = read(`/proc/${pid}/task/${tid}/comm`);
      if (!comm || !AUDIO_THREAD.test(comm)) continue;
      const s = read(`/proc/${pid}/task/${tid}/schedstat`);
      if (s) out.set(`${pid}/${tid}`, Number(s.split(' ')[0]));
    }
  }
  return out;
}

/**
 * CPU the audio threads used between two snapshots; threads born in between count from zero.
 * @param {Map<string, number>} a
 * @param {Map<string, number>} b
 * @returns {number} ms
 */
export function cpuMsBetween(a, b) {
  let ns = 0;
  for (const [k, v] of b) ns += v - (a.get(k) ?? 0);
  return ns / 1e6;
}

/** @param {number[]} pids  peak resident set (VmHWM) of the renderers, bytes */
export function peakRss(pids) {
  let total = 0;
  for (const pid of pids) {
    const m = /VmHWM:\s+(\d+) kB/.exec(read(`/proc/${pid}/status`) ?? '');
    if (m) total += Number(m[1]) * 1024;
  }
  return total;
}
