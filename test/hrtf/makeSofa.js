// Builds small synthetic SOFA files in memory with h5wasm, so each test states exactly what the
// file holds. The real files prove h5wasm's format handling; these prove our interpretation.
import h5wasm from 'h5wasm';

let counter = 0;

/**
 * @param {object} spec
 * @param {Record<string, string>} [spec.attrs]  global attributes (defaults: SOFA, SimpleFreeFieldHRIR)
 * @param {Record<string, {data: number[]|Float64Array, shape: number[], attrs?: Record<string,string>}|null>} spec.vars
 *   null removes a default variable
 * @returns {Promise<Uint8Array>}
 */
export async function makeSofa({ attrs = {}, vars }) {
  const { FS } = await h5wasm.ready;
  const path = `/synthetic-${++counter}.sofa`;
  const f = new h5wasm.File(path, 'w');
  const globals = { Conventions: 'SOFA', SOFAConventions: 'SimpleFreeFieldHRIR', SOFAConventionsVersion: '1.0', ...attrs };
  for (const [k, v] of Object.entries(globals)) if (v != null) f.create_attribute(k, v);
  for (const [name, v] of Object.entries(vars)) {
    if (v == null) continue;
    const ds = f.create_dataset({ name, data: Float64Array.from(v.data), shape: v.shape, dtype: '<d' });
    for (const [k, a] of Object.entries(v.attrs ?? {})) ds.create_attribute(k, a);
  }
  f.close();
  const bytes = FS.readFile(path);
  FS.unlink(path);
  return new Uint8Array(bytes);
}

/**
 * A valid SimpleFreeFieldHRIR: M directions (az list in degrees, el 0 unless given), impulses.
 * IR of direction m, ear r: a single sample of value (r ? -1 : 1) * (m + 1) / (M + 1) at tap m % N.
 * @param {{az?: number[], el?: number[], r?: number[], N?: number, fs?: number}} [o]
 */
export function basicVars(o = {}) {
  const az = o.az ?? [0, 60, 120, 180, 240, 300, 30, 90];
  const M = az.length;
  const el = o.el ?? az.map(() => 0);
  const r = o.r ?? az.map(() => 1.5);
  const N = o.N ?? 16;
  const ir = new Float64Array(M * 2 * N);
  for (let m = 0; m < M; m++) {
    ir[(2 * m) * N + (m % N)] = (m + 1) / (M + 1);
    ir[(2 * m + 1) * N + (m % N)] = -(m + 1) / (M + 1);
  }
  return {
    'Data.IR': { data: ir, shape: [M, 2, N] },
    'Data.SamplingRate': { data: [o.fs ?? 48000], shape: [1], attrs: { Units: 'hertz' } },
    SourcePosition: {
      data: az.flatMap((a, m) => [a, el[m], r[m]]), shape: [M, 3], attrs: { Type: 'spherical', Units: 'degree, degree, metre' },
    },
    'Data.Delay': { data: [0, 0], shape: [1, 2] },
  };
}
