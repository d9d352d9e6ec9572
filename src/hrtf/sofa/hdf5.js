// Guarded access to h5wasm. Every call into the WASM library can throw (or abort) on fuzzed files,
// and HDF5 prints its diagnostics to stderr instead of throwing them: we capture that text so the
// user sees the innermost cause ("truncated file: eof = 40384 …") and the console stays clean.

import { HrtfError } from './HrtfError.js';
import { MAX_ELEMENTS } from './limits.js';

/** HDF5's signature; the superblock may also sit at 512, 1024, 2048, … (user block). */
const HDF5_MAGIC = [0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];

let libraryPromise = null;
let crashed = false;
let diagnostics = '';
let fileCounter = 0;

/**
 * @param {Uint8Array} bytes
 * @returns {boolean} the HDF5 signature is at offset 0 or at a power-of-two user-block offset
 */
export function looksLikeHdf5(bytes) {
  for (let off = 0; off + 8 <= bytes.length; off = off === 0 ? 512 : off * 2) {
    if (HDF5_MAGIC.every((b, i) => bytes[off + i] === b)) return true;
  }
  return false;
}

// Loaded on first use only: h5wasm is ~4 MB of JavaScript with the WASM inlined.
async function library() {
  if (!libraryPromise) {
    libraryPromise = import('h5wasm').then(async (mod) => {
      // The classes are named exports; bundlers may wrap the namespace, so look in both places.
      const pick = (k) => mod[k] ?? mod.default?.[k];
      const h5wasm = { File: pick('File'), Dataset: pick('Dataset'), Attribute: pick('Attribute') };
      const Module = await pick('ready');
      const stderr = Module.FS.getStream(2);
      if (stderr) {
        const decoder = new TextDecoder();
        stderr.stream_ops = {
          ...stderr.stream_ops,
          write: (_stream, buffer, offset, length) => {
            if (diagnostics.length < 20000) diagnostics += decoder.decode(buffer.subarray(offset, offset + length));
            return length;
          },
        };
      }
      return { h5wasm, Module };
    });
  }
  return libraryPromise;
}

// The most specific line of an HDF5 error stack is its last "#NNN: … in func(): message".
function innermostDiagnostic() {
  const lines = diagnostics.split('\n').filter((l) => /^\s*#\d+:/.test(l));
  diagnostics = '';
  if (lines.length === 0) return '';
  const m = /\(\):\s*(.*)$/.exec(lines[lines.length - 1]);
  return m ? m[1].trim() : '';
}

/**
 * Runs fn, turning any library failure into an HrtfError that says what we were reading.
 * @template T
 * @param {string} what
 * @param {() => T} fn
 * @returns {T}
 */
function guarded(what, fn) {
  if (crashed) throw new HrtfError('The HDF5 library crashed on an earlier file; reload the page to read SOFA files again.', { fatal: true });
  diagnostics = '';
  try {
    const out = fn();
    diagnostics = '';
    return out;
  } catch (e) {
    if (e instanceof HrtfError) throw e;
    const detail = innermostDiagnostic() || (e && e.message) || String(e);
    if (e instanceof WebAssembly.RuntimeError) {
      crashed = true;
      throw new HrtfError(`The HDF5 library crashed while reading ${what} (${detail}); the file is corrupt.`, { fatal: true });
    }
    throw new HrtfError(`Cannot read ${what}: ${detail}`);
  }
}

/**
 * @typedef {object} NumericDataset
 * @property {number[]} shape
 * @property {Float64Array} data  row-major
 */

/**
 * @typedef {object} Hdf5Reader
 * @property {(name: string) => boolean} has
 * @property {(name: string) => NumericDataset | null} numeric  null when absent
 * @property {(name: string, objectPath?: string) => string | null} attribute  as text; null when absent
 * @property {() => void} close
 */

/**
 * Opens an in-memory HDF5 file. The caller must close() it (in a finally).
 * @param {Uint8Array} bytes
 * @param {string} name  for messages
 * @returns {Promise<Hdf5Reader>}
 */
export async function openHdf5(bytes, name) {
  if (!(bytes instanceof Uint8Array)) throw new HrtfError(`${name}: expected the file's bytes (Uint8Array)`);
  if (!looksLikeHdf5(bytes)) {
    throw new HrtfError(`${name} is not a SOFA file: SOFA files are HDF5 (netCDF-4), and this one has no HDF5 signature.`);
  }
  let lib;
  try {
    lib = await library();
  } catch (e) {
    throw new HrtfError(`The HDF5 reader (h5wasm) could not be loaded: ${e && e.message}`);
  }
  const { h5wasm, Module } = lib;
  const path = `/sofa-${++fileCounter}.h5`;
  guarded(`${name} into memory`, () => Module.FS.writeFile(path, bytes));
  let file = null;
  const unlink = () => { try { Module.FS.unlink(path); } catch { /* already gone */ } };
  try {
    file = guarded(`${name}`, () => {
      const f = new h5wasm.File(path, 'r');
      // h5wasm does not throw when H5Fopen fails: it hands back a negative id.
      if (typeof f.file_id !== 'bigint' || f.file_id < 0n) throw new Error(innermostDiagnostic() || 'HDF5 could not open it');
      return f;
    });
  } catch (e) {
    unlink();
    if (e instanceof HrtfError && !e.fatal) throw new HrtfError(`${name} is not a readable HDF5/SOFA file (${e.message.replace(/^Cannot read [^:]*: /, '')}).`);
    throw e;
  }
  const names = guarded(`the variable list of ${name} (the file is damaged)`, () => file.keys());
  const present = new Set(Array.isArray(names) ? names : []);

  return {
    has: (v) => present.has(v),
    numeric(v) {
      if (!present.has(v)) return null;
      return guarded(`variable ${v}`, () => {
        const ds = file.get(v);
        if (!(ds instanceof h5wasm.Dataset)) throw new HrtfError(`${name}: variable ${v} is damaged (not a readable dataset)`);
        const meta = ds.metadata;
        const shape = Array.isArray(meta?.shape) ? meta.shape.map(Number) : null;
        if (!shape || shape.some((d) => !Number.isInteger(d) || d < 0)) throw new HrtfError(`${name}: ${v} has no valid shape`);
        // 0 = H5T_INTEGER, 1 = H5T_FLOAT: anything else (strings, compounds) is not numeric data.
        if (meta.type !== 0 && meta.type !== 1) throw new HrtfError(`${name}: ${v} is not numeric`);
        const n = shape.reduce((a, b) => a * b, 1);
        if (n > MAX_ELEMENTS) throw new HrtfError(`${name}: ${v} claims ${shape.join('×')} values, far more than any HRTF set`);
        const value = n === 0 ? new Float64Array(0) : ds.value;
        if (value == null || typeof value.length !== 'number' || value.length !== n) {
          throw new HrtfError(`${name}: ${v} returned ${value?.length ?? 'no'} values for shape ${shape.join('×')}`);
        }
        const data = new Float64Array(n);
        for (let i = 0; i < n; i++) data[i] = Number(value[i]);
        return { shape, data };
      });
    },
    attribute(attr, objectPath = '/') {
      if (objectPath !== '/' && !present.has(objectPath)) return null;
      return guarded(`attribute ${attr}`, () => {
        const owner = objectPath === '/' ? file : file.get(objectPath);
        if (!owner || typeof owner.path !== 'string') return null;
        const attrNames = Module.get_attribute_names(file.file_id, owner.path);
        if (!Array.isArray(attrNames) || !attrNames.includes(attr)) return null;
        return attributeText(new h5wasm.Attribute(file.file_id, owner.path, attr).value);
      });
    },
    close() {
      try { file.close(); } catch { /* a corrupt file may not close cleanly; the memory file goes anyway */ }
      diagnostics = '';
      unlink();
    },
  };
}

function attributeText(value) {
  if (value == null) return '';
  if (typeof value === 'string') return value;
  if (typeof value === 'number' || typeof value === 'bigint') return String(value);
  if (ArrayBuffer.isView(value) || Array.isArray(value)) return Array.from(/** @type {ArrayLike<unknown>} */ (value), String).join(', ');
  return String(value);
}
