// SOFA (AES69) → HrirSet. Reads SimpleFreeFieldHRIR, GeneralFIR with two receivers and
// SimpleFreeFieldHRTF; everything else is refused with a message saying why. Receiver 0 is the
// left ear by SOFA convention; ReceiverPosition is not consulted (older files store the opposite sign).

import { HrtfError } from './HrtfError.js';
import { openHdf5 } from './hdf5.js';
import { parseCoordinateSystem, toCartesian } from './coordinates.js';
import { expandRows } from './rows.js';
import { toHeadFrame } from './headFrame.js';
import { planDirections } from './directions.js';
import { applyDelays } from './delay.js';
import { spectrumGeometry, inverseRealDft } from './spectrum.js';
import { validateHrirSet } from './validate.js';

/** @typedef {import('../types.js').HrirSet} HrirSet */
/** @typedef {import('./hdf5.js').Hdf5Reader} Hdf5Reader */

const FIR_CONVENTIONS = new Set(['SimpleFreeFieldHRIR', 'GeneralFIR']);
const TF_CONVENTIONS = new Set(['SimpleFreeFieldHRTF']);

/**
 * What the reader did on the way, for the CLI and the UI's "about this HRTF" line.
 * @typedef {object} SofaReport
 * @property {string} convention
 * @property {number} measurements       M in the file
 * @property {number} fileTaps           N in the file (before Data.Delay)
 * @property {{radius:number, count:number}[]} droppedRadii
 * @property {number} mergedDuplicates
 * @property {{applied:boolean, minSamples:number, maxSamples:number, fractional:boolean}} delay
 * @property {boolean} listenerRotated   ListenerView/Up were not +x/+z
 * @property {boolean} fromSpectrum      IRs computed from SimpleFreeFieldHRTF spectra
 */

/**
 * @param {Uint8Array} bytes
 * @param {{name?: string}} [options]
 * @returns {Promise<HrirSet>}
 */
export async function readSofa(bytes, options = {}) {
  return (await readSofaDetailed(bytes, options)).hrirSet;
}

/**
 * @param {Uint8Array} bytes
 * @param {{name?: string}} [options]
 * @returns {Promise<{hrirSet: HrirSet, report: SofaReport}>}
 */
export async function readSofaDetailed(bytes, options = {}) {
  const name = options.name || 'SOFA file';
  const file = await openHdf5(bytes, name);
  try {
    return convert(file, name);
  } catch (e) {
    if (e instanceof HrtfError) {
      if (e.fatal || e.message.startsWith(name)) throw e;
      throw new HrtfError(`${name}: ${e.message}`, { fatal: e.fatal });
    }
    // Our own code should never get here; if it does, the user still gets a message, not a crash.
    throw new HrtfError(`${name}: unexpected problem while reading (${e && e.message})`);
  } finally {
    file.close();
  }
}

/**
 * @param {Hdf5Reader} f
 * @param {string} name
 */
function convert(f, name) {
  const conventions = f.attribute('Conventions');
  if (conventions == null || conventions.trim().toUpperCase() !== 'SOFA') {
    throw new HrtfError(`${name} is an HDF5 file but not SOFA (its Conventions attribute is ${conventions == null ? 'missing' : `"${conventions}"`})`);
  }
  const convention = (f.attribute('SOFAConventions') ?? '').trim();
  const isTf = TF_CONVENTIONS.has(convention);
  if (!FIR_CONVENTIONS.has(convention) && !isTf) {
    throw new HrtfError(`convention "${convention || '(none)'}" is not supported: Walkthrough reads SimpleFreeFieldHRIR, GeneralFIR (two receivers) and SimpleFreeFieldHRTF`);
  }

  const { irs, M, N, sampleRate, delays } = isTf ? readSpectra(f) : readImpulseResponses(f);
  const geometry = readGeometry(f, M);
  const plan = planDirections(geometry.vectors);
  const delayed = applyDelays(irs, delays ?? new Float64Array(M * 2), M, N, sampleRate);
  const L = delayed.length;
  const count = plan.groups.length;
  const left = new Float32Array(count * L);
  const right = new Float32Array(count * L);
  plan.groups.forEach((members, g) => {
    for (const r of [0, 1]) {
      const src = delayed.irs[r];
      const out = r === 0 ? left : right;
      for (let n = 0; n < L; n++) {
        let acc = 0;
        for (const m of members) acc += src[m * L + n];
        out[g * L + n] = acc / members.length;
      }
    }
  });

  const version = (f.attribute('SOFAConventionsVersion') ?? '').trim();
  const meta = buildMeta(f, name, `${convention}${version ? ` ${version}` : ''}`, delayed);
  /** @type {HrirSet} */
  const hrirSet = {
    sampleRate, length: L, count, azimuth: plan.azimuth, elevation: plan.elevation, radius: plan.radius, left, right, meta,
  };
  validateHrirSet(hrirSet, name);
  return {
    hrirSet,
    report: {
      convention: meta.convention,
      measurements: M,
      fileTaps: N,
      droppedRadii: plan.droppedRadii,
      mergedDuplicates: plan.merged,
      delay: { applied: delayed.applied, minSamples: delayed.minSamples, maxSamples: delayed.maxSamples, fractional: delayed.fractional },
      listenerRotated: geometry.rotated,
      fromSpectrum: isTf,
    },
  };
}

/** @param {Hdf5Reader} f @param {string} v */
function required(f, v) {
  const ds = f.numeric(v);
  if (ds == null) throw new HrtfError(`the required variable ${v} is missing`);
  return ds;
}

/** @param {Hdf5Reader} f @param {string} v @returns {{M:number, R:number, N:number}} */
function dataShape(f, ds, v) {
  if (ds.shape.length === 4) throw new HrtfError(`${v} has 4 dimensions (${ds.shape.join('×')}): multi-emitter (M×R×N×E) data is not supported`);
  if (ds.shape.length !== 3) throw new HrtfError(`${v} must be M×R×N, it is ${ds.shape.join('×') || 'a scalar'}`);
  const [M, R, N] = ds.shape;
  if (R !== 2) throw new HrtfError(`${v} has ${R} receivers; binaural data needs exactly 2 (left, right)`);
  if (M < 1 || N < 1) throw new HrtfError(`${v} is empty (${ds.shape.join('×')})`);
  return { M, R, N };
}

/** @param {Hdf5Reader} f */
function readSampleRate(f, M, fallback) {
  const ds = f.numeric('Data.SamplingRate');
  if (ds == null) {
    if (fallback != null) return fallback;
    throw new HrtfError('the required variable Data.SamplingRate is missing');
  }
  if (ds.data.length !== 1 && ds.data.length !== M) throw new HrtfError(`Data.SamplingRate has ${ds.data.length} values; expected 1 or ${M}`);
  const fs = ds.data[0];
  if (!ds.data.every((x) => x === fs)) throw new HrtfError('Data.SamplingRate differs between measurements; one set needs one rate');
  const units = (f.attribute('Units', 'Data.SamplingRate') ?? 'hertz').trim().toLowerCase();
  if (!['hertz', 'hz', ''].includes(units)) throw new HrtfError(`Data.SamplingRate is in "${units}"; expected hertz`);
  if (!Number.isFinite(fs)) throw new HrtfError(`Data.SamplingRate is ${fs}`);
  return fs;
}

/** @param {Hdf5Reader} f */
function readDelays(f, M) {
  const ds = f.numeric('Data.Delay');
  if (ds == null) return null;
  return expandRows(ds, M, 2, 'Data.Delay');
}

/** @param {Hdf5Reader} f */
function readImpulseResponses(f) {
  const ds = required(f, 'Data.IR');
  const { M, N } = dataShape(f, ds, 'Data.IR');
  const sampleRate = readSampleRate(f, M, null);
  const left = new Float64Array(M * N);
  const right = new Float64Array(M * N);
  for (let m = 0; m < M; m++) {
    left.set(ds.data.subarray((2 * m) * N, (2 * m + 1) * N), m * N);
    right.set(ds.data.subarray((2 * m + 1) * N, (2 * m + 2) * N), m * N);
  }
  return { irs: [left, right], M, N, sampleRate, delays: readDelays(f, M) };
}

/** @param {Hdf5Reader} f */
function readSpectra(f) {
  const re = required(f, 'Data.Real');
  const im = required(f, 'Data.Imag');
  const { M, N: K } = dataShape(f, re, 'Data.Real');
  if (im.shape.join('×') !== re.shape.join('×')) throw new HrtfError(`Data.Imag (${im.shape.join('×')}) and Data.Real (${re.shape.join('×')}) differ in shape`);
  const freqs = required(f, 'N');
  if (freqs.data.length !== K) throw new HrtfError(`N lists ${freqs.data.length} frequencies but Data.Real has ${K} bins`);
  const { length: L, sampleRate: derived } = spectrumGeometry(freqs.data, f.has('Data.SamplingRate') ? readSampleRate(f, M, null) : null);
  const sampleRate = readSampleRate(f, M, derived);
  const irs = [new Float64Array(M * L), new Float64Array(M * L)];
  for (let m = 0; m < M; m++) {
    for (let r = 0; r < 2; r++) {
      const off = (2 * m + r) * K;
      inverseRealDft(re.data.subarray(off, off + K), im.data.subarray(off, off + K), L, irs[r].subarray(m * L, (m + 1) * L));
    }
  }
  return { irs, M, N: L, sampleRate, delays: readDelays(f, M) };
}

/** @param {Hdf5Reader} f @param {string} v @param {number} M @param {[number,number,number]|null} fallback */
function positions(f, v, M, fallback) {
  const ds = f.numeric(v);
  if (ds == null) {
    if (fallback == null) throw new HrtfError(`the required variable ${v} is missing`);
    const out = new Float64Array(M * 3);
    for (let m = 0; m < M; m++) out.set(fallback, 3 * m);
    return out;
  }
  const cs = parseCoordinateSystem(f.attribute('Type', v), f.attribute('Units', v), v);
  const rows = expandRows(ds, M, 3, v);
  for (let i = 0; i < rows.length; i++) if (!Number.isFinite(rows[i])) throw new HrtfError(`${v} holds a non-finite value (${rows[i]}) in row ${Math.floor(i / 3)}`);
  return toCartesian(rows, cs);
}

/** @param {Hdf5Reader} f @param {number} M */
function readGeometry(f, M) {
  const source = positions(f, 'SourcePosition', M, null);
  const listener = positions(f, 'ListenerPosition', M, [0, 0, 0]);
  const view = positions(f, 'ListenerView', M, [1, 0, 0]);
  const up = positions(f, 'ListenerUp', M, [0, 0, 1]);
  const rel = new Float64Array(M * 3);
  for (let i = 0; i < rel.length; i++) rel[i] = source[i] - listener[i];
  return toHeadFrame(rel, view, up);
}

const META_ATTRIBUTES = {
  author: 'AuthorContact', organization: 'Organization', references: 'References', comment: 'Comment',
  database: 'DatabaseName', listener: 'ListenerShortName', history: 'History', dateCreated: 'DateCreated',
};

/** @param {Hdf5Reader} f */
function buildMeta(f, name, convention, delayed) {
  const text = (a) => (f.attribute(a) ?? '').trim();
  const fallbackTitle = [text('DatabaseName'), text('ListenerShortName')].filter(Boolean).join(' — ');
  /** @type {import('../types.js').HrirSet['meta']} */
  const meta = { title: text('Title') || fallbackTitle || name, license: text('License'), source: name, convention };
  for (const [k, a] of Object.entries(META_ATTRIBUTES)) {
    const v = text(a);
    if (v) meta[k] = v;
  }
  meta.delay = delayed.applied
    ? `Data.Delay applied (${delayed.minSamples}–${delayed.maxSamples} samples${delayed.fractional ? ', fractional' : ''}; common ${delayed.minSamples} dropped)`
    : 'none';
  return meta;
}
