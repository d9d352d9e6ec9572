// Plausibility limits a real HRIR set satisfies. Fuzzed files open and return garbage (a sample of
// -231, a radius of 1e300): checking against these is what turns garbage into a clear message.

/** A measured HRIR sample stays well below this; corrupt files give hundreds. */
export const MAX_ABS_SAMPLE = 4;
export const MIN_SAMPLE_RATE = 8000;
export const MAX_SAMPLE_RATE = 384000;
/** Fewer directions cannot define even a first-order decoder. */
export const MIN_DIRECTIONS = 6;
export const MAX_DIRECTIONS = 100000;
export const MAX_TAPS = 65536;
/** Measurement radii beyond this are corrupt data, not an anechoic chamber. */
export const MAX_RADIUS = 1000;
/** Samples we are willing to read from one dataset (protects the WASM heap from absurd shapes). */
export const MAX_ELEMENTS = 1 << 27;
