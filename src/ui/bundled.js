// The scenes and HRTF sets that ship with the app (files under scenes/ and public/hrtf/).

export const BUNDLED_SCENES = [
  { id: 'paper-fig2', label: 'Paper Fig. 2: noise + Oktava array', url: 'scenes/paper-fig2.json' },
  { id: 'ensemble-hall', label: 'Ensemble in a hall', url: 'scenes/ensemble-hall.json' },
  { id: 'large-32', label: 'Large scene (32 sources)', url: 'scenes/large-32.json' },
];

export const BUNDLED_HRTFS = [
  { id: 'ku100', label: 'Neumann KU100 (TH Köln, CC BY-SA 3.0)', url: 'hrtf/FHK_HRIR_L2354.hrir' },
  { id: 'kemar', label: 'MIT KEMAR (Gardner & Martin)', url: 'hrtf/MIT_KEMAR_normal_pinna.hrir' },
];

/** Orders each type allows (docs/conventions.md). */
export const ORDER_RANGE = { '3D': [1, 4], '2D': [1, 15], mixed: [1, 10] };
