// Runtime limits the engine applies while the listener moves, stated rather than silent: a
// researcher reading a render must be able to tell a physical result from a clamp. Each kind of
// clamp is reported once, at its first occurrence, with a count of the ticks it lasted.

import { nfcMinDistance } from '../acoustics/nfc.js';
import { SPEED_OF_SOUND } from '../acoustics/propagation.js';
import { COINCIDENCE_EPSILON } from '../acoustics/frame.js';
import { POSITION_LIMIT } from '../acoustics/poseGuard.js';

const POSE_KEYS = /** @type {const} */ (['x', 'y', 'z', 'yaw', 'pitch', 'roll']);

export class ClampNotes {
  constructor() {
    /** @type {Map<string, {message:string, count:number}>} */
    this.entries = new Map();
  }

  /**
   * @param {string} kind   one entry per kind
   * @param {() => string} message  built only the first time
   */
  add(kind, message) {
    const e = this.entries.get(kind);
    if (e) e.count++;
    else this.entries.set(kind, { message: message(), count: 1 });
  }

  /** @returns {string[]} */
  list() {
    return [...this.entries.values()].map((e) => (e.count > 1 ? `${e.message} (${e.count} times)` : e.message));
  }

  /**
   * A requested pose against the one the engine kept (finitePose).
   * @param {Partial<import('../acoustics/types.js').Pose>} requested
   * @param {import('../acoustics/types.js').Pose} kept
   * @param {number} time s
   */
  observePose(requested, kept, time) {
    for (const k of POSE_KEYS) {
      const v = requested ? requested[k] : undefined;
      if (v === undefined) continue;
      if (typeof v !== 'number' || !Number.isFinite(v)) {
        this.add(`pose-${k}`, () => `t = ${fmt(time)} s: pose ${k} = ${describe(v)} ignored, kept the last finite value ${fmt(kept[k])}`);
      } else if (v !== kept[k]) {
        this.add(`limit-${k}`, () => `t = ${fmt(time)} s: listener ${k} = ${fmt(v)} m clamped to ${fmt(kept[k])} m (±${POSITION_LIMIT} m)`);
      }
    }
  }

  /**
   * One frame's paths against the limits of the graph.
   * @param {import('../acoustics/types.js').RenderPlan} plan
   * @param {import('../acoustics/types.js').FrameParams} frame
   * @param {number} time s
   * @param {number} refRadius NFC reference radius, m
   */
  observeFrame(plan, frame, time, refRadius) {
    const n = frame.distance.length;
    const nfcMin = plan.settings.order >= 1 ? nfcMinDistance(refRadius, plan.settings.order) : 0;
    for (let i = 0; i < n; i++) {
      const r = frame.distance[i];
      if (r / SPEED_OF_SOUND > plan.maxDelay) {
        this.add('delay-cap', () => `t = ${fmt(time)} s: ${plan.paths[i].id} is ${fmt(r)} m away, its delay is capped at the `
          + `plan's maxDelay ${fmt(plan.maxDelay)} s (${fmt(plan.maxDelay * SPEED_OF_SOUND)} m): the listener is far outside the room`);
      }
      if (r < COINCIDENCE_EPSILON) {
        this.add('coincident', () => `t = ${fmt(time)} s: the listener is on ${plan.paths[i].id}: no direction, `
          + 'heard through W only with gain g0·γ');
      }
      if (plan.paths[i].nfc && r < nfcMin) {
        this.add('nfc-clamp', () => `t = ${fmt(time)} s: ${plan.paths[i].id} is ${fmt(r)} m away, closer than the NFC limit `
          + `${fmt(nfcMin)} m (24 dB boost at order ${plan.settings.order}): its NFC filters use ${fmt(nfcMin)} m`);
      }
    }
  }
}

/** @param {number} v */
function fmt(v) {
  return Number(v.toPrecision(4)).toString();
}

/** @param {unknown} v */
function describe(v) {
  return typeof v === 'number' ? String(v) : JSON.stringify(v) ?? String(v);
}
