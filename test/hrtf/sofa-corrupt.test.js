import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { readSofa } from '../../src/hrtf/sofa/readSofa.js';
import { HrtfError } from '../../src/hrtf/sofa/HrtfError.js';
import { validateHrirSet } from '../../src/hrtf/sofa/validate.js';
import { bundled, corruptDir, corruptFiles } from './files.js';

// libmysofa's fuzzed files. For each: the outcome we assert and a fragment of the message.
// None of them opens into a usable set; a new file added to the folder must be listed here.
const expected = {
  'fail-issue-75.sofa': /ListenerPosition is damaged/,
  'fail-issue-76.sofa': /ListenerPosition is damaged/,
  'fail-issue-82.sofa': /not a readable HDF5\/SOFA file \(incorrect metadata checksum/,
  'fail-issue-130.sofa': /SourcePosition is damaged/,
  'fail-issue-135.sofa': /variable list .* damaged/,
  'fail-issue-136.sofa': /Data\.IR is missing/,
  'fail-issue-137.sofa': /Data\.IR is damaged/,
  'fail-issue-138.sofa': /Data\.IR is missing/,
  'fail-issue-156.sofa': /not a readable HDF5\/SOFA file \(incorrect metadata checksum/,
  'fail-issue-163.sofa': /truncated file/,
  'fail-issue-167a.sofa': /not SOFA \(its Conventions attribute is missing\)/,
  'fail-issue-168.sofa': /variable list .* damaged/,
  'fail-issue-171.sofa': /variable list .* damaged/,
  'fail-issue-173.sofa': /truncated file/,
};

describe('every fuzzed file in corrupt/ is rejected clearly, never a crash', () => {
  it('the table covers every file in the folder', () => {
    expect(corruptFiles()).toEqual(Object.keys(expected).sort());
  });

  for (const file of corruptFiles()) {
    it(file, async () => {
      const bytes = new Uint8Array(readFileSync(join(corruptDir, file)));
      const outcome = await readSofa(bytes, { name: file }).then((set) => ({ set }), (error) => ({ error }));
      if (outcome.set) {
        // Should a future h5wasm open it, what comes out must still pass every check.
        expect(() => validateHrirSet(outcome.set)).not.toThrow();
        throw new Error(`${file} now opens; update the table`);
      }
      expect(outcome.error).toBeInstanceOf(HrtfError);
      expect(outcome.error.fatal).toBe(false);
      expect(outcome.error.message).toContain(file);
      expect(outcome.error.message).toMatch(expected[file]);
      expect(outcome.error.message).not.toMatch(/undefined|NaN|\[object/);
    });
  }

  it('after all the corrupt files, a good file still reads (the library state is intact)', async () => {
    const set = await readSofa(bundled('MIT_KEMAR_normal_pinna.sofa'));
    expect(set.count).toBe(710);
  });
});
