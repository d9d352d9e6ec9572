import { describe, it, expect } from 'vitest';
import { fitLine, median, relativeSpread } from '../../bench/lib/stats.js';
import { capacity, quantumBudgetUs } from '../../bench/lib/capacity.js';
import { nodesPerPath, guessUsPerQuantum } from '../../bench/lib/grid.js';
import { settingLabel, encoderOf } from '../../bench/lib/sweep.js';

describe('fitLine', () => {
  it('recovers an exact line', () => {
    const x = [1, 4, 16, 64];
    const fit = fitLine(x, x.map((v) => 3 + 2 * v));
    expect(fit.fixed).toBeCloseTo(3, 10);
    expect(fit.slope).toBeCloseTo(2, 10);
    expect(fit.r2).toBeCloseTo(1, 12);
  });
  it('says null when the x values cannot define a slope', () => {
    expect(fitLine([5, 5, 5], [1, 2, 3])).toBeNull();
    expect(fitLine([1], [1])).toBeNull();
  });
});

describe('median and spread', () => {
  it('are the textbook values', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(relativeSpread([1, 2, 3])).toBeCloseTo(1, 12);
  });
});

describe('capacity', () => {
  it('fits cost = fixed + paths × slope and counts the paths in half a quantum', () => {
    const pts = [1, 10, 100].map((paths) => ({ paths, usPerQuantum: 100 + 10 * paths }));
    const c = capacity(pts, 48000);
    // One quantum at 48 kHz is 128 / 48000 s; half of it, minus the fixed part, over the slope.
    const half = (0.5 * 128 * 1e6) / 48000;
    expect(quantumBudgetUs(48000)).toBeCloseTo((128 / 48000) * 1e6, 9);
    expect(c.usPerPathQuantum).toBeCloseTo(10, 9);
    expect(c.fixedUsPerQuantum).toBeCloseTo(100, 9);
    expect(c.pathsAtRealTime).toBe(Math.floor((half - 100) / 10));
  });
  it('reports an unknown capacity for a flat or falling sweep instead of infinity', () => {
    expect(capacity([{ paths: 1, usPerQuantum: 50 }, { paths: 10, usPerQuantum: 40 }], 48000).pathsAtRealTime).toBeNull();
  });
});

describe('encoder settings', () => {
  it('labels both encoders apart and defaults ours to the worklet', () => {
    const w = settingLabel({ engine: 'ours', type: '3D', order: 2, imageOrder: 0 });
    const n = settingLabel({ engine: 'ours', type: '3D', order: 2, imageOrder: 0, encoder: 'nodes' });
    expect(w).not.toBe(n);
    expect(w).toContain('worklet');
    expect(n).toContain('GainNode');
    expect(encoderOf({ engine: 'ours', type: '3D', order: 2, imageOrder: 0 })).toBe('worklet');
    expect(encoderOf({ engine: 'panner', type: '3D', order: 1, imageOrder: 0 })).toBeNull();
  });
  it('counts (N+1)² gains per path only for the GainNode encoder', () => {
    expect(nodesPerPath(25, 'nodes')).toBe(25 + 3);
    expect(nodesPerPath(25, 'worklet')).toBeLessThan(nodesPerPath(4, 'nodes'));
    expect(guessUsPerQuantum('ours', 100, 25, 'worklet')).toBeLessThan(guessUsPerQuantum('ours', 100, 25, 'nodes'));
  });
});
