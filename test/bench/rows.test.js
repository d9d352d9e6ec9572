import { describe, it, expect } from 'vitest';
import { silenceRow, encoderRows } from '../../bench/lib/pruning.js';
import { logTicks, niceCeil, esc } from '../../bench/lib/svgKit.js';

describe('silenceRow', () => {
  it('divides the CPU of each span by its audio length', () => {
    // 2 s of sound cost 300 ms; from the silence probe (at 500 ms CPU) to the end (900 ms), 4 s.
    const row = silenceRow({ encoder: 'worklet', paths: 28, soundSpan: 2, silenceSpan: 4, subnormal: 0, silentPeak: 0 }, 900, { soundEnd: 300, silence: 500 });
    expect(row.soundMsPerSecond).toBeCloseTo(150, 12);
    expect(row.silenceMsPerSecond).toBeCloseTo(100, 12);
    expect(row.ratio).toBeCloseTo(100 / 150, 12);
  });
  it('gives unknown values, not NaN, without the CPU probe', () => {
    const row = silenceRow({ encoder: 'nodes', paths: 1, soundSpan: 2, silenceSpan: 4, subnormal: 0, silentPeak: 0 }, null, {});
    expect(row.soundMsPerSecond).toBeNull();
    expect(row.silenceMsPerSecond).toBeNull();
    expect(row.ratio).toBeNull();
  });
});

describe('encoderRows', () => {
  it('pairs each GainNode setting with the worklet at the same type, order and image order', () => {
    const c = (encoder, order, io, paths) => ({ setting: { engine: 'ours', type: '3D', order, imageOrder: io, encoder }, usPerPathQuantum: 1000 / paths, pathsAtRealTime: paths });
    const rows = encoderRows([c('worklet', 4, 0, 120), c('worklet', 4, 1, 60), c('nodes', 4, 0, 30), c('nodes', 3, 0, 50)]);
    expect(rows).toHaveLength(2);
    expect(rows[0].pathsRatio).toBeCloseTo(4, 12);
    expect(rows[1].workletPaths).toBeNull();
    expect(rows[1].pathsRatio).toBeNull();
  });
});

describe('svgKit', () => {
  it('ticks a log axis at 1, 2, 5 per decade', () => {
    expect(logTicks(1, 100)).toEqual([1, 2, 5, 10, 20, 50, 100]);
    expect(logTicks(0, 10)).toEqual([]);
  });
  it('rounds axis maxima up to 1, 2, 2.5, 5 × 10^k', () => {
    expect(niceCeil(3.2)).toBe(5);
    expect(niceCeil(2.1)).toBe(2.5);
    expect(niceCeil(0.07)).toBeCloseTo(0.1, 12);
    expect(niceCeil(0)).toBe(1);
  });
  it('escapes markup', () => {
    expect(esc('a<b & "c"')).toBe('a&lt;b &amp; &quot;c&quot;');
  });
});
