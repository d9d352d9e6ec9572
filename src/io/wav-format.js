// WAVE format tags and the WAVE_FORMAT_EXTENSIBLE sub-format GUIDs (mmreg.h / ksmedia.h).

export const WAVE_FORMAT_PCM = 0x0001;
export const WAVE_FORMAT_IEEE_FLOAT = 0x0003;
export const WAVE_FORMAT_EXTENSIBLE = 0xfffe;

// KSDATAFORMAT_SUBTYPE_* is {tag-0000-0010-8000-00AA00389B71}; the first three GUID fields are
// stored little-endian, so the tag comes first as a 32-bit little-endian word.
const GUID_TAIL = [0x00, 0x00, 0x10, 0x00, 0x80, 0x00, 0x00, 0xaa, 0x00, 0x38, 0x9b, 0x71];

/**
 * The 16 bytes of the sub-format GUID for a classic format tag.
 * @param {number} tag  e.g. WAVE_FORMAT_PCM
 * @returns {Uint8Array}
 */
export function subFormatGuid(tag) {
  return Uint8Array.from([tag & 0xff, (tag >> 8) & 0xff, 0, 0, ...GUID_TAIL]);
}

/**
 * The classic format tag a sub-format GUID stands for, or null if it is not a KSDATAFORMAT GUID.
 * @param {Uint8Array} guid  16 bytes
 * @returns {number|null}
 */
export function formatFromGuid(guid) {
  for (let i = 0; i < 12; i++) if (guid[4 + i] !== GUID_TAIL[i]) return null;
  if (guid[2] !== 0 || guid[3] !== 0) return null;
  const tag = guid[0] | (guid[1] << 8);
  return tag === WAVE_FORMAT_PCM || tag === WAVE_FORMAT_IEEE_FLOAT ? tag : null;
}
