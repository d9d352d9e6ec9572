// From a sweep over the number of paths to the two numbers the report is about:
//   cost per quantum = fixed + paths × usPerPathQuantum      (least squares over the sweep)
//   pathsAtRealTime  = paths whose cost fits in 50 % of one core's real-time budget
// 50 % because a live AudioContext on this machine starts to underrun between ~50 % and ~76 % load.
import { fitLine } from './stats.js';

export const QUANTUM = 128;
export const LOAD_LIMIT = 0.5;

/** @param {number} sampleRate */
export const quantumBudgetUs = (sampleRate) => (QUANTUM / sampleRate) * 1e6;

/**
 * @param {{paths:number, usPerQuantum:number}[]} points  one per K, medians
 * @param {number} sampleRate
 */
export function capacity(points, sampleRate) {
  const fit = fitLine(points.map((p) => p.paths), points.map((p) => p.usPerQuantum));
  if (!fit) return null;
  const budget = LOAD_LIMIT * quantumBudgetUs(sampleRate);
  // A negative slope is noise on a flat sweep; the capacity is then unknown, not infinite.
  const pathsAtRealTime = fit.slope > 0 ? Math.max(0, (budget - Math.max(0, fit.fixed)) / fit.slope) : null;
  return {
    fixedUsPerQuantum: fit.fixed,
    usPerPathQuantum: fit.slope,
    r2: fit.r2,
    pathsAtRealTime: pathsAtRealTime === null ? null : Math.floor(pathsAtRealTime),
    budgetUs: budget,
  };
}
