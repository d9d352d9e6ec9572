// latest.svg: left, real-time factor (render-thread CPU) against K, log–log, one line per engine and
// setting at image order 0, with the 50 % load line (RTF 2); right, paths at real time as bars.

// Our worklet encoder in solid lines, the GainNode encoder dashed, baselines dotted.
import { esc, COLOURS } from './svgKit.js';
import { encoderOf } from './sweep.js';

const W = 1020, H = 460;
/** @param {any} s a sweep setting */
const dash = (s) => (s.engine !== 'ours' ? ' stroke-dasharray="2,2"' : encoderOf(s) === 'nodes' ? ' stroke-dasharray="6,3"' : '');

/**
 * @param {{label:string, setting:any, points:any[]}[]} sweeps
 * @param {{label:string, pathsAtRealTime:number|null, setting:any}[]} caps
 */
export function chartSvg(sweeps, caps) {
  const shown = sweeps.filter((s) => s.setting.imageOrder === 0 && !s.setting.nfc && !s.setting.still);
  const pts = shown.flatMap((s) => s.points.filter((p) => p.rtfCpu > 0));
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="11">`, `<rect width="${W}" height="${H}" fill="white"/>`];
  // Left panel.
  const L = { x: 60, y: 30, w: 420, h: 390 };
  // Legend bottom-left: lines start high at K = 1 and fall to the right.
  const legendY = (i) => L.y + L.h - 8 - (shown.length - 1 - i) * 12;
  const ks = pts.map((p) => p.K), rs = pts.map((p) => p.rtfCpu);
  const kx = [Math.log10(Math.min(1, ...ks)), Math.log10(Math.max(2, ...ks))];
  const ry = [Math.floor(Math.log10(Math.min(1, ...rs))), Math.ceil(Math.log10(Math.max(10, ...rs)))];
  const X = (k) => L.x + ((Math.log10(k) - kx[0]) / (kx[1] - kx[0])) * L.w;
  const Y = (r) => L.y + L.h - ((Math.log10(r) - ry[0]) / (ry[1] - ry[0])) * L.h;
  out.push(`<text x="${L.x}" y="18" font-size="13">Real-time factor (render-thread CPU) vs K objects, image order 0</text>`);
  out.push(`<rect x="${L.x}" y="${L.y}" width="${L.w}" height="${L.h}" fill="none" stroke="#999"/>`);
  for (let e = ry[0]; e <= ry[1]; e++) {
    out.push(`<line x1="${L.x}" x2="${L.x + L.w}" y1="${Y(10 ** e)}" y2="${Y(10 ** e)}" stroke="#eee"/><text x="${L.x - 6}" y="${Y(10 ** e) + 4}" text-anchor="end">${10 ** e}</text>`);
  }
  for (const k of [...new Set(ks)]) out.push(`<text x="${X(k)}" y="${L.y + L.h + 14}" text-anchor="middle">${k}</text>`);
  out.push(`<line x1="${L.x}" x2="${L.x + L.w}" y1="${Y(2)}" y2="${Y(2)}" stroke="#d62728" stroke-dasharray="5,3"/><text x="${L.x + L.w - 4}" y="${Y(2) - 4}" text-anchor="end" fill="#d62728">RTF 2 = 50 % of a core</text>`);
  out.push(`<text x="${L.x + L.w / 2}" y="${L.y + L.h + 30}" text-anchor="middle">K (log)</text>`);
  shown.forEach((s, i) => {
    const c = COLOURS[i % COLOURS.length];
    const line = s.points.filter((p) => p.rtfCpu > 0).map((p) => `${X(p.K).toFixed(1)},${Y(p.rtfCpu).toFixed(1)}`);
    if (line.length) out.push(`<polyline points="${line.join(' ')}" fill="none" stroke="${c}" stroke-width="1.6"${dash(s.setting)}/>`);
    out.push(`<line x1="${L.x + 6}" x2="${L.x + 18}" y1="${legendY(i) - 3}" y2="${legendY(i) - 3}" stroke="${c}" stroke-width="2"${dash(s.setting)}/><text x="${L.x + 22}" y="${legendY(i)}" font-size="10">${esc(s.label.replace(', image order 0', ''))}</text>`);
  });
  // Right panel.
  const bars = caps.filter((c) => c.setting.imageOrder === 0 && !c.setting.nfc && !c.setting.still && c.pathsAtRealTime != null);
  const R = { x: 760, y: 30, w: 220, h: 400 };
  const max = Math.max(1, ...bars.map((b) => b.pathsAtRealTime));
  const bh = Math.min(24, (R.h - 10) / Math.max(1, bars.length));
  out.push(`<text x="${R.x - 250}" y="18" font-size="13">Paths at real time (50 % of one core), image order 0</text>`);
  bars.forEach((b, i) => {
    const y = R.y + i * bh;
    const w = (b.pathsAtRealTime / max) * R.w;
    const c = b.setting.engine !== 'ours' ? '#ff7f0e' : encoderOf(b.setting) === 'nodes' ? '#9ecae1' : '#1f77b4';
    out.push(`<text x="${R.x - 6}" y="${y + bh * 0.65}" text-anchor="end">${esc(b.label.replace(', image order 0', ''))}</text>`);
    out.push(`<rect x="${R.x}" y="${y + 2}" width="${w.toFixed(1)}" height="${(bh - 4).toFixed(1)}" fill="${c}"/><text x="${R.x + w + 4}" y="${y + bh * 0.65}">${b.pathsAtRealTime}</text>`);
  });
  out.push('</svg>');
  return out.join('\n');
}
