// The one harmony all demo instruments share, a bar per chord (Am - F - C - G), so any mix of
// loops sounds like one ensemble. Each part draws its notes from its own register.

/** Bar by bar: chord name and its tones as note names, lowest first, per register. */
export const PROGRESSION = Object.freeze([
  { chord: 'Am', bass: ['A1', 'E2', 'A2'], pad: ['A2', 'E3', 'C4'], arp: ['A3', 'C4', 'E4', 'A4'] },
  { chord: 'F', bass: ['F1', 'C2', 'F2'], pad: ['F2', 'C3', 'A3'], arp: ['F3', 'A3', 'C4', 'F4'] },
  { chord: 'C', bass: ['C2', 'G2', 'C3'], pad: ['C3', 'G3', 'E4'], arp: ['C4', 'E4', 'G4', 'C5'] },
  { chord: 'G', bass: ['G1', 'D2', 'G2'], pad: ['G2', 'D3', 'B3'], arp: ['G3', 'B3', 'D4', 'G4'] },
]);
