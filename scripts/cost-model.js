// Turns the benchmark's per-path costs into a small model the page uses to estimate its render
// load where the browser reports none: µs per path per 128-frame quantum ≈ a + b·C, with C the
// Ambisonics channel count, fitted per encoder on the image-order-0 rows (least disturbed), plus
// the extra cost of a path with NFC.
//   node scripts/cost-model.js [bench/results/latest.json] > src/ui/costModel.json
import { readFileSync } from 'node:fs';

const CHANNELS = { '3D': (n) => (n + 1) ** 2, '2D': (n) => 2 * n + 1, mixed: (n) => 2 * n + 2 };

const file = process.argv[2] || 'bench/results/latest.json';
const bench = JSON.parse(readFileSync(file, 'utf8'));
/** @type {Record<string, [number, number][]>} encoder → (channels, µs per path) points */
const points = {};
for (const c of bench.capacity || []) {
  const s = c.setting || {};
  if (s.engine !== 'ours' || s.imageOrder !== 0 || s.nfc || !(c.usPerPathQuantum > 0) || !CHANNELS[s.type]) continue;
  (points[s.encoder || 'nodes'] ??= []).push([CHANNELS[s.type](s.order), c.usPerPathQuantum]);
}
/** @type {Record<string, {a:number, b:number, points:number, nfc?:number}>} */
const model = {};
for (const [encoder, pts] of Object.entries(points)) {
  const n = pts.length;
  const mx = pts.reduce((s, p) => s + p[0], 0) / n;
  const my = pts.reduce((s, p) => s + p[1], 0) / n;
  const sxx = pts.reduce((s, p) => s + (p[0] - mx) ** 2, 0);
  const b = sxx > 0 ? Math.max(0, pts.reduce((s, p) => s + (p[0] - mx) * (p[1] - my), 0) / sxx) : 0;
  const a = Math.max(0, my - b * mx);
  model[encoder] = { a: Math.round(a * 100) / 100, b: Math.round(b * 1000) / 1000, points: n };
}
// An NFC path adds its AudioWorklet: the extra cost over the model, from the "NFC on all" rows.
for (const c of bench.capacity || []) {
  const s = c.setting || {};
  const m = model[s.encoder || 'nodes'];
  if (s.engine !== 'ours' || !s.nfc || !m || !(c.usPerPathQuantum > 0) || !CHANNELS[s.type]) continue;
  m.nfc = Math.round(Math.max(0, c.usPerPathQuantum - (m.a + m.b * CHANNELS[s.type](s.order))) * 100) / 100;
}
process.stdout.write(`${JSON.stringify({ source: file, date: bench.date, model }, null, 2)}\n`);
