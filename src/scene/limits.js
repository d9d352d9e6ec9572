// Where "renderable" stops being "plausible": values past these thresholds still render, so the
// validator only warns. Kept apart from the defaults because these are judgement calls, not
// behaviour, and may be tuned without changing what any scene sounds like.

export const SCENE_LIMITS = Object.freeze({
  /** m: a room over 1 km is more likely a unit mistake (millimetres?) than a hall */
  maxRoomSize: 1000,
  /** distance exponent α of eq. (6): beyond 4 sources vanish within a step or two */
  maxDistanceExponent: 4,
  /** g0 of eq. (6) above 1 makes sources louder close up than the far-field law at 1 m */
  maxNearGain: 1,
  /** linear object gain: +20 dB */
  maxGain: 10,
  /** m: array capsules further apart than this no longer sample one point of the field */
  maxCenterDistance: 10,
  /** m: how far outside a wall a point may sit and still count as on it (rounding of cos 90°) */
  roomTolerance: 1e-9,
});
