// reports/tradeoff.svg: binaural error against paths at real time (image order 0, worklet encoder),
// four panels (LSD and ITD, sphere and horizontal plane). One marker per type, order and decoder:
// colour = type, shape = method, filled = max-rE off; the order is written next to the marker.
import { esc, niceCeil, logTicks, marker } from './svgKit.js';

const TYPE_COLOURS = { '3D': '#1f77b4', '2D': '#d62728', mixed: '#2ca02c' };
const SHAPES = { magls: 'circle', vls: 'triangle' };
const PW = 430, PH = 300, PAD = { l: 56, r: 16, t: 30, b: 40 };

/**
 * @param {import('./tradeoff.js').TradeoffRow[]} rows
 * @param {number} [imageOrder]
 */
export function tradeoffSvg(rows, imageOrder = 0) {
  const shown = rows.filter((r) => r.cost[imageOrder]?.pathsAtRealTime > 0);
  const W = 2 * PW, H = 2 * PH + 50;
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="11">`, `<rect width="100%" height="100%" fill="white"/>`];
  if (!shown.length) {
    out.push(`<text x="20" y="40">No setting has both an accuracy row and a measured capacity at image order ${imageOrder}.</text>`, '</svg>');
    return out.join('\n') + '\n';
  }
  const xs = shown.map((r) => r.cost[imageOrder].pathsAtRealTime);
  // Axis ends on the 1-2-5 ticks around the data, so the markers spread over the panel.
  const lo = Math.min(...xs), hi = Math.max(...xs);
  const ticks = logTicks(10 ** Math.floor(Math.log10(lo)), 10 ** Math.ceil(Math.log10(hi)));
  const x0 = Math.max(...ticks.filter((t) => t <= lo)), x1 = Math.min(...ticks.filter((t) => t >= hi));
  const span = x1 > x0 ? [x0, x1] : [x0 / 2, x0 * 2];
  const panels = [['lsdDb', 'sphere', 'LSD (dB), sphere'], ['lsdDb', 'horizontal', 'LSD (dB), horizontal plane'],
    ['itdUs', 'sphere', 'ITD error (µs), sphere'], ['itdUs', 'horizontal', 'ITD error (µs), horizontal plane']];
  panels.forEach(([metric, scope, title], i) => {
    const ox = (i % 2) * PW, oy = Math.floor(i / 2) * PH;
    const yMax = niceCeil(Math.max(...shown.map((r) => r[scope][metric])));
    const left = ox + PAD.l, right = ox + PW - PAD.r, top = oy + PAD.t, bottom = oy + PH - PAD.b;
    const px = (v) => left + ((Math.log10(v) - Math.log10(span[0])) / (Math.log10(span[1]) - Math.log10(span[0]))) * (right - left);
    const py = (v) => bottom - (v / yMax) * (bottom - top);
    out.push(`<text x="${left}" y="${oy + 18}" font-weight="bold">${esc(title)}</text>`);
    out.push(`<rect x="${left}" y="${top}" width="${right - left}" height="${bottom - top}" fill="none" stroke="#999"/>`);
    for (let k = 0; k <= 4; k++) {
      const v = (yMax * k) / 4;
      out.push(`<line x1="${left}" x2="${right}" y1="${py(v).toFixed(1)}" y2="${py(v).toFixed(1)}" stroke="#eee"/><text x="${left - 4}" y="${(py(v) + 4).toFixed(1)}" text-anchor="end">${+v.toPrecision(3)}</text>`);
    }
    for (const t of logTicks(span[0], span[1])) out.push(`<text x="${px(t).toFixed(1)}" y="${bottom + 14}" text-anchor="middle">${t}</text>`);
    out.push(`<text x="${(left + right) / 2}" y="${bottom + 30}" text-anchor="middle">paths at real time (50 % of a core), image order ${imageOrder}, log</text>`);
    for (const r of shown) {
      const x = px(r.cost[imageOrder].pathsAtRealTime), y = py(r[scope][metric]);
      const c = TYPE_COLOURS[r.type] ?? '#000';
      out.push(marker(SHAPES[r.method] ?? 'square', x, y, c, !r.maxRE, 4, `${r.type} N=${r.order} ${r.decoder}: ${r[scope][metric].toFixed(2)}, ${r.cost[imageOrder].pathsAtRealTime} paths`));
      // The label once per type and order, beside the magls + no max-rE marker.
      if (r.method === 'magls' && !r.maxRE) out.push(`<text x="${(x + 6).toFixed(1)}" y="${(y - 4).toFixed(1)}" font-size="9" fill="${c}">${r.order}</text>`);
    }
  });
  let lx = 16;
  const ly = 2 * PH + 28;
  for (const [type, c] of Object.entries(TYPE_COLOURS)) {
    out.push(marker('circle', lx + 4, ly, c, true), `<text x="${lx + 12}" y="${ly + 4}">${type}</text>`);
    lx += 70;
  }
  out.push(marker('circle', lx + 4, ly, '#555', true), `<text x="${lx + 12}" y="${ly + 4}">magls</text>`);
  out.push(marker('triangle', lx + 74, ly, '#555', true), `<text x="${lx + 82}" y="${ly + 4}">vls</text>`);
  out.push(marker('circle', lx + 134, ly, '#555', false), `<text x="${lx + 142}" y="${ly + 4}">hollow = max-rE on; the number is the order N</text>`);
  out.push('</svg>');
  return out.join('\n') + '\n';
}
