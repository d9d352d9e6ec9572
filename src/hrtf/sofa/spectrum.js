// SimpleFreeFieldHRTF stores complex spectra (Data.Real/Data.Imag) on the bins 0…fs/2 only: the
// negative-frequency half of a real impulse response is the complex conjugate of the positive one,
// so we rebuild it by Hermitian symmetry and take the inverse DFT. The spectrum is read as
// X[k] = Σ h[n]·e^(−j2πkn/L) (no 1/L on the forward side), the convention of MATLAB's fft and SOFA
// exporters. Imaginary parts at DC and Nyquist cannot belong to a real IR and are ignored.

import { HrtfError } from './HrtfError.js';

/**
 * @param {Float64Array} frequencies  K bin frequencies in Hz (the SOFA N variable)
 * @param {number|null} fileRate      Data.SamplingRate if the file has one
 * @returns {{length:number, sampleRate:number}}
 */
export function spectrumGeometry(frequencies, fileRate) {
  const K = frequencies.length;
  if (K < 2) throw new HrtfError(`SimpleFreeFieldHRTF needs at least 2 frequency bins, the file has ${K}`);
  const df = frequencies[1] - frequencies[0];
  if (!(df > 0) || !Number.isFinite(df)) throw new HrtfError('SimpleFreeFieldHRTF: the frequencies (N) do not increase');
  if (Math.abs(frequencies[0]) > 1e-6 * df) {
    throw new HrtfError(`SimpleFreeFieldHRTF: the first frequency bin is ${frequencies[0]} Hz; an inverse DFT needs bins starting at 0 Hz`);
  }
  for (let k = 1; k < K; k++) {
    if (Math.abs(frequencies[k] - k * df) > 1e-6 * df * Math.max(1, k)) {
      throw new HrtfError(`SimpleFreeFieldHRTF: frequency bins are not equally spaced (bin ${k} is ${frequencies[k]} Hz, expected ${k * df} Hz)`);
    }
  }
  const sampleRate = fileRate ?? 2 * frequencies[K - 1];
  const length = Math.round(sampleRate / df);
  if (!Number.isFinite(length) || Math.abs(length - sampleRate / df) > 1e-6 * length) {
    throw new HrtfError(`SimpleFreeFieldHRTF: bin spacing ${df} Hz does not divide the sample rate ${sampleRate} Hz`);
  }
  if (K > Math.floor(length / 2) + 1) {
    throw new HrtfError(`SimpleFreeFieldHRTF: ${K} bins reach above the Nyquist frequency ${sampleRate / 2} Hz`);
  }
  return { length, sampleRate };
}

/**
 * Inverse real DFT of one half-spectrum; bins missing above the stored ones are taken as zero.
 * @param {Float64Array} re   K
 * @param {Float64Array} im   K
 * @param {number} L          output length
 * @param {Float64Array} out  L samples, overwritten
 */
export function inverseRealDft(re, im, L, out) {
  const K = re.length;
  const nyquist = L % 2 === 0 ? L / 2 : -1;
  const cos = new Float64Array(L);
  const sin = new Float64Array(L);
  for (let j = 0; j < L; j++) {
    cos[j] = Math.cos((2 * Math.PI * j) / L);
    sin[j] = Math.sin((2 * Math.PI * j) / L);
  }
  for (let n = 0; n < L; n++) {
    let acc = re[0];
    for (let k = 1; k < K; k++) {
      // The angle index is reduced modulo L so the table lookup stays exact for large n·k.
      const j = (k * n) % L;
      if (k === nyquist) acc += re[k] * cos[j];
      else acc += 2 * (re[k] * cos[j] - im[k] * sin[j]);
    }
    out[n] = acc / L;
  }
}
