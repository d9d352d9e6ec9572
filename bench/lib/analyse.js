// Capacity of every engine and setting from its sweep, and our capacity as a ratio to the baselines.
import { capacity } from './capacity.js';
import { pathsPerObject } from './grid.js';
import { RATE } from './sweep.js';

/**
 * @param {{setting:any, label:string, points:any[]}[]} sweeps
 */
export function capacities(sweeps) {
  return sweeps.map((sw) => {
    const measured = sw.points.filter((p) => p.usPerQuantum > 0);
    const cpu = capacity(measured.map((p) => ({ paths: p.paths, usPerQuantum: p.usPerQuantum })), RATE);
    const best = capacity(measured.map((p) => ({ paths: p.paths, usPerQuantum: p.minUsPerQuantum ?? p.usPerQuantum })), RATE);
    const wall = capacity(measured.map((p) => ({ paths: p.paths, usPerQuantum: p.wallUsPerQuantum })), RATE);
    const per = sw.setting.engine === 'resonance' ? 1 : pathsPerObject(sw.setting.imageOrder);
    return {
      label: sw.label,
      setting: sw.setting,
      points: measured.length,
      maxPathsMeasured: Math.max(0, ...measured.map((p) => p.paths)),
      cpuMeasured: measured.length > 0 && measured.every((p) => p.cpuMeasured),
      ...(cpu ?? { fixedUsPerQuantum: null, usPerPathQuantum: null, r2: null, pathsAtRealTime: null }),
      objectsAtRealTime: cpu?.pathsAtRealTime == null ? null : Math.floor(cpu.pathsAtRealTime / per),
      bestUsPerPathQuantum: best?.usPerPathQuantum ?? null,
      bestPathsAtRealTime: best?.pathsAtRealTime ?? null,
      wallUsPerPathQuantum: wall?.usPerPathQuantum ?? null,
      wallPathsAtRealTime: wall?.pathsAtRealTime ?? null,
    };
  });
}

/**
 * Ratios of our capacity to each baseline: to PannerNode per path at the same image order (the same
 * paths), to Resonance per object (its room comes with every source, ours with image order ≥ 1).
 * @param {ReturnType<typeof capacities>} caps
 */
export function ratios(caps) {
  const find = (pred) => caps.find((c) => pred(c.setting));
  const ratio = (a, b) => (a != null && b != null && b > 0 ? a / b : null);
  return caps.filter((c) => c.setting.engine === 'ours' && !c.setting.nfc && !c.setting.still).map((c) => {
    const s = c.setting;
    const panner = find((o) => o.engine === 'panner' && o.imageOrder === s.imageOrder);
    const ra1 = find((o) => o.engine === 'resonance' && o.order === 1);
    const ra3 = find((o) => o.engine === 'resonance' && o.order === 3);
    return {
      label: c.label,
      setting: s,
      vsPannerPaths: ratio(c.pathsAtRealTime, panner?.pathsAtRealTime),
      vsResonance1Objects: ratio(c.objectsAtRealTime, ra1?.objectsAtRealTime),
      vsResonance3Objects: ratio(c.objectsAtRealTime, ra3?.objectsAtRealTime),
    };
  });
}
