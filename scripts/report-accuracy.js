// npm run report:accuracy — how closely each binaural decoder reproduces the measured HRIRs.
//
// For every direction of the bundled HRTF (FHK KU100, Lebedev grid of 2354 points) a plane wave is
// encoded (shBasis) and decoded through the SH-domain filters: h_ear(d) = sum_i Y_i(d) f_ear,i.
// It is compared with the measured HRIR at d by
//   ILD error  |ILD_dec - ILD_hrir|, broadband energy ratio, dB;
//   ITD error  |ITD_dec - ITD_hrir|, cross-correlation lag of the ears low-passed by a 4th-order
//              Butterworth at 1.5 kHz (src/dsp/binauralCues.js), us;
//   LSD        RMS over third-octave bands 125 Hz - 16 kHz of the level difference, both ears, dB.
// Sphere: means weighted by each direction's solid angle (Voronoi cells, src/hrtf/decoder/
// quadrature.js). Horizontal: the 56 directions at elevation 0, weighted by azimuth spacing.
// Writes reports/accuracy.md, reports/accuracy.svg and reports/accuracy.json (the same rows, for
// scripts/report-tradeoff.js).

import { readFile, writeFile, mkdir } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { readSofa } from '../src/hrtf/sofa/readSofa.js';
import { designDecoder } from '../src/hrtf/design.js';
import { shBasis } from '../src/ambisonics/sh.js';
import { gridWeights } from '../src/hrtf/decoder/quadrature.js';
import { ildDb, itdSeconds, thirdOctaveCentres, bandEnergies, logSpectralDistanceDb } from '../src/dsp/binauralCues.js';
import { esc, niceCeil } from '../bench/lib/svgKit.js';

const root = fileURLToPath(new URL('..', import.meta.url));
const HRTF = 'hrtf/FHK_HRIR_L2354.sofa';
/** @type {{type: import('../src/acoustics/types.js').AmbiType, order: number}[]} */
const CONFIGS = [
  ...[1, 2, 3, 4].map((order) => ({ type: /** @type {const} */ ('3D'), order })),
  ...[1, 2, 4, 8, 15].map((order) => ({ type: /** @type {const} */ ('2D'), order })),
  ...[2, 4, 10].map((order) => ({ type: /** @type {const} */ ('mixed'), order })),
];
/** @type {('vls'|'magls')[]} */
const METHODS = ['vls', 'magls'];
const CENTRES = thirdOctaveCentres(125, 16000);
const HORIZONTAL_RAD = (0.5 * Math.PI) / 180;

/** Cues of one pair of ear responses. */
function cues(left, right, fs) {
  return {
    ild: ildDb(left, right),
    itd: itdSeconds(left, right, fs),
    bandsL: bandEnergies(left, fs, CENTRES),
    bandsR: bandEnergies(right, fs, CENTRES),
  };
}

/** Weights for the elevation-0 ring: half the azimuth gap to each neighbour. */
function ringWeights(az) {
  const idx = az.map((a, i) => [((a % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI), i]).sort((p, q) => p[0] - q[0]);
  const w = new Map();
  idx.forEach((_, k) => {
    const prev = idx[(k - 1 + idx.length) % idx.length][0], next = idx[(k + 1) % idx.length][0];
    const gap = (((next - prev) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI) || 2 * Math.PI;
    w.set(idx[k][1], gap / 2 / (2 * Math.PI));
  });
  return w;
}

async function main() {
  const set = await readSofa(new Uint8Array(await readFile(root + HRTF)), { name: HRTF });
  const fs = set.sampleRate, M = set.count, L = set.length;
  const { weights, covered } = gridWeights(set.azimuth, set.elevation);
  const horizontal = [];
  for (let d = 0; d < M; d++) if (Math.abs(set.elevation[d]) <= HORIZONTAL_RAD) horizontal.push(d);
  const ring = ringWeights(horizontal.map((d) => set.azimuth[d]));
  const ringW = new Map(horizontal.map((d, k) => [d, ring.get(k)]));

  const truth = [];
  for (let d = 0; d < M; d++) truth.push(cues(set.left.subarray(d * L, (d + 1) * L), set.right.subarray(d * L, (d + 1) * L), fs));

  const rows = [];
  for (const { type, order } of CONFIGS) {
    for (const method of METHODS) {
      for (const maxRE of [false, true]) {
        const dec = designDecoder(set, { type, order, method, maxRE });
        const y = new Float64Array(dec.channels);
        const hl = new Float64Array(dec.length), hr = new Float64Array(dec.length);
        const acc = { sphere: [0, 0, 0], horizontal: [0, 0, 0] };
        for (let d = 0; d < M; d++) {
          const wS = weights[d] / covered, wH = ringW.get(d) ?? 0;
          shBasis(type, order, set.azimuth[d], set.elevation[d], y);
          hl.fill(0); hr.fill(0);
          for (let i = 0; i < dec.channels; i++) {
            const fl = dec.left[i], fr = dec.right[i], g = y[i];
            for (let t = 0; t < dec.length; t++) { hl[t] += g * fl[t]; hr[t] += g * fr[t]; }
          }
          const c = cues(hl, hr, fs), t = truth[d];
          const e = [
            Math.abs(c.ild - t.ild),
            Math.abs(c.itd - t.itd) * 1e6,
            (logSpectralDistanceDb(c.bandsL, t.bandsL) + logSpectralDistanceDb(c.bandsR, t.bandsR)) / 2,
          ];
          for (let k = 0; k < 3; k++) { acc.sphere[k] += wS * e[k]; acc.horizontal[k] += wH * e[k]; }
        }
        rows.push({ type, order, channels: dec.channels, taps: dec.length, rate: dec.sampleRate, method, maxRE, ...acc });
        process.stdout.write(`${type} N=${order} ${method}${maxRE ? ' maxRE' : ''}: sphere ILD ${acc.sphere[0].toFixed(2)} dB, ITD ${acc.sphere[1].toFixed(0)} us, LSD ${acc.sphere[2].toFixed(2)} dB\n`);
      }
    }
  }
  await mkdir(root + 'reports', { recursive: true });
  await writeFile(root + 'reports/accuracy.md', markdown(rows, set, horizontal.length));
  await writeFile(root + 'reports/accuracy.svg', svg(rows));
  await writeFile(root + 'reports/accuracy.json', `${JSON.stringify(jsonRows(rows, set), null, 1)}\n`);
  process.stdout.write('wrote reports/accuracy.md, reports/accuracy.svg and reports/accuracy.json\n');
}

// Errors keyed by name, so readers do not depend on the order of the arrays above.
function jsonRows(rows, set) {
  const named = (a) => ({ ildDb: a[0], itdUs: a[1], lsdDb: a[2] });
  return {
    hrtf: HRTF, directions: set.count, taps: set.length, sampleRate: set.sampleRate,
    rows: rows.map((r) => ({ type: r.type, order: r.order, channels: r.channels, taps: r.taps, convolutionMacsPerSecond: convMacs(r), method: r.method, maxRE: r.maxRE, sphere: named(r.sphere), horizontal: named(r.horizontal) })),
  };
}

function markdown(rows, set, nH) {
  const f = (v, p) => v.toFixed(p);
  const lines = [
    '# Decoder accuracy against the measured HRIRs',
    '',
    `HRTF: \`${HRTF}\` (${set.meta.comment || set.meta.title}, ${set.count} directions, ${set.length} taps, ${set.sampleRate} Hz, R = ${set.radius} m).`,
    'Generated by `npm run report:accuracy` (scripts/report-accuracy.js); method in its header comment.',
    '',
    'A plane wave from each measured direction is encoded and decoded; errors are mean absolute',
    'differences from the measured HRIR: **ILD** (broadband, dB), **ITD** (cross-correlation of the ears',
    'low-passed by a 4th-order Butterworth at 1.5 kHz, µs), **LSD** (RMS third-octave level difference',
    `125 Hz–16 kHz, mean of both ears, dB). *Sphere*: solid-angle weighted over all ${set.count} directions;`,
    `*horizontal*: the ${nH} directions at elevation 0. 2D and mixed decoders are horizontal formats:`,
    'read their sphere columns as what happens to elevated sources.',
    '',
    'Decoders as `designDecoder` builds them by default (docs/decoders.md): MagLS with a 1024-point FFT',
    'and the cut-on max(N·c/(2π·8.75 cm), 2 kHz); max-rE dual band (basic below the same frequency,',
    'max-rE above); mixed = the 2D decoder of order N on the horizon plus a fitted first-order height',
    'channel.',
    '',
    '*Cost*: the decoder runs one stereo ConvolverNode per channel; **MMAC/s** is the work of those',
    'convolutions per second of audio written as direct-form multiply-adds (2 ears × channels × taps ×',
    'sample rate; the browser convolves by FFT, which is cheaper, but in the same proportion).',
    '',
    '| type | N | channels | MMAC/s | method | maxRE | ILD sphere | ITD sphere | LSD sphere | ILD horiz. | ITD horiz. | LSD horiz. |',
    '|---|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|',
  ];
  for (const r of rows) {
    lines.push(`| ${r.type} | ${r.order} | ${r.channels} | ${f(convMacs(r) / 1e6, 0)} | ${r.method} | ${r.maxRE ? 'on' : 'off'} | ${f(r.sphere[0], 2)} | ${f(r.sphere[1], 0)} | ${f(r.sphere[2], 2)} | ${f(r.horizontal[0], 2)} | ${f(r.horizontal[1], 0)} | ${f(r.horizontal[2], 2)} |`);
  }
  lines.push('', 'Plot: `reports/accuracy.svg` (error against channel count = convolutions per ear).', '');
  return lines.join('\n');
}

/** Direct-form multiply-adds per second of audio of a decoder's convolutions (both ears). */
function convMacs(r) {
  return 2 * r.channels * r.taps * r.rate;
}

// --- a small SVG line-chart writer: 2 rows (sphere, horizontal) x 3 metrics ---------------------

const COLOURS = { '3D': '#1f77b4', '2D': '#d62728', mixed: '#2ca02c' };

function svg(rows) {
  const W = 300, H = 220, pad = { l: 48, r: 12, t: 28, b: 36 };
  const metrics = [['ILD error (dB)', 0], ['ITD error (µs)', 1], ['LSD (dB)', 2]];
  const scopes = [['sphere', 'sphere'], ['horizontal', 'horizontal plane']];
  const xs = rows.map((r) => r.channels);
  const xMin = Math.log2(Math.min(...xs)), xMax = Math.log2(Math.max(...xs));
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${3 * W}" height="${2 * H + 60}" font-family="sans-serif" font-size="11">`,
    `<rect width="100%" height="100%" fill="white"/>`];
  scopes.forEach(([key, label], row) => {
    metrics.forEach(([name, k], col) => {
      const ox = col * W, oy = row * H;
      const yMax = niceCeil(Math.max(...rows.map((r) => r[key][k])));
      const px = (c) => ox + pad.l + ((Math.log2(c) - xMin) / (xMax - xMin || 1)) * (W - pad.l - pad.r);
      const py = (v) => oy + H - pad.b - (v / yMax) * (H - pad.t - pad.b);
      out.push(`<text x="${ox + pad.l}" y="${oy + 16}" font-weight="bold">${esc(name)}, ${esc(label)}</text>`);
      out.push(`<line x1="${px(2 ** xMin)}" y1="${py(0)}" x2="${px(2 ** xMax)}" y2="${py(0)}" stroke="black"/>`);
      out.push(`<line x1="${px(2 ** xMin)}" y1="${py(0)}" x2="${px(2 ** xMin)}" y2="${py(yMax)}" stroke="black"/>`);
      for (let i = 0; i <= 4; i++) {
        const v = (yMax * i) / 4;
        out.push(`<text x="${px(2 ** xMin) - 4}" y="${py(v) + 4}" text-anchor="end">${+v.toPrecision(3)}</text>`);
      }
      for (const c of [4, 8, 16, 32]) if (Math.log2(c) >= xMin - 1e-9 && Math.log2(c) <= xMax + 1e-9) {
        out.push(`<text x="${px(c)}" y="${py(0) + 14}" text-anchor="middle">${c}</text>`);
      }
      out.push(`<text x="${ox + W / 2}" y="${oy + H - 6}" text-anchor="middle">channels (log scale)</text>`);
      for (const type of ['3D', '2D', 'mixed']) for (const method of METHODS) for (const maxRE of [false, true]) {
        const pts = rows.filter((r) => r.type === type && r.method === method && r.maxRE === maxRE);
        const d = pts.map((r, i) => `${i ? 'L' : 'M'}${px(r.channels).toFixed(1)},${py(r[key][k]).toFixed(1)}`).join(' ');
        const dash = method === 'magls' ? '' : ' stroke-dasharray="5,3"';
        out.push(`<path d="${d}" fill="none" stroke="${COLOURS[type]}" stroke-width="${maxRE ? 1 : 2}"${dash}/>`);
      }
    });
  });
  // Legend
  let lx = 10;
  const ly = 2 * H + 30;
  for (const type of ['3D', '2D', 'mixed']) {
    out.push(`<line x1="${lx}" y1="${ly}" x2="${lx + 24}" y2="${ly}" stroke="${COLOURS[type]}" stroke-width="2"/><text x="${lx + 28}" y="${ly + 4}">${type}</text>`);
    lx += 80;
  }
  out.push(`<text x="${lx}" y="${ly + 4}">solid = magls, dashed = vls; thick = maxRE off, thin = maxRE on</text>`);
  out.push('</svg>');
  return out.join('\n') + '\n';
}

main().catch((e) => {
  process.stderr.write(`report-accuracy: ${e && e.message ? e.message : e}\n`);
  process.exit(1);
});
