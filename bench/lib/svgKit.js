// The few SVG pieces every chart here needs (bench/results/latest.svg, reports/accuracy.svg,
// reports/tradeoff.svg): escaping, round axis limits, log-axis ticks, a frame with gridlines and
// point markers. Hand-written SVG keeps the reports free of a plotting dependency.

/** @param {unknown} s  text for an SVG element or attribute */
export const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');

export const COLOURS = ['#1f77b4', '#2ca02c', '#9467bd', '#8c564b', '#17becf', '#bcbd22', '#e377c2', '#7f7f7f', '#ff7f0e', '#d62728', '#000000', '#aec7e8'];

/**
 * The next "round" number at or above v (1, 2, 2.5, 5 × a power of ten), for an axis maximum.
 * @param {number} v
 */
export function niceCeil(v) {
  if (!(v > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}

/**
 * Ticks of a log axis from lo to hi: 1, 2, 5 × powers of ten.
 * @param {number} lo  > 0
 * @param {number} hi  >= lo
 * @returns {number[]}
 */
export function logTicks(lo, hi) {
  if (!(lo > 0 && hi >= lo)) return [];
  const out = [];
  for (let e = Math.floor(Math.log10(lo)); e <= Math.ceil(Math.log10(hi)); e++) {
    for (const m of [1, 2, 5]) {
      const v = m * 10 ** e;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push(v);
    }
  }
  return out;
}

/**
 * A marker centred on (x, y).
 * @param {'circle'|'triangle'|'square'|'diamond'} shape
 * @param {number} x
 * @param {number} y
 * @param {string} colour
 * @param {boolean} filled
 * @param {number} [r]  half size, px
 * @param {string} [title]  shown on hover
 */
export function marker(shape, x, y, colour, filled, r = 4, title = '') {
  const paint = `fill="${filled ? colour : 'white'}" stroke="${colour}" stroke-width="1.4"`;
  const tip = title ? `<title>${esc(title)}</title>` : '';
  const pts = (list) => list.map(([a, b]) => `${(x + a).toFixed(1)},${(y + b).toFixed(1)}`).join(' ');
  if (shape === 'circle') return `<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="${r}" ${paint}>${tip}</circle>`;
  if (shape === 'square') return `<rect x="${(x - r).toFixed(1)}" y="${(y - r).toFixed(1)}" width="${2 * r}" height="${2 * r}" ${paint}>${tip}</rect>`;
  if (shape === 'diamond') return `<polygon points="${pts([[0, -r * 1.3], [r * 1.3, 0], [0, r * 1.3], [-r * 1.3, 0]])}" ${paint}>${tip}</polygon>`;
  return `<polygon points="${pts([[0, -r * 1.2], [r * 1.1, r * 0.8], [-r * 1.1, r * 0.8]])}" ${paint}>${tip}</polygon>`;
}
