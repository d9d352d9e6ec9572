import { describe, it, expect } from 'vitest';
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { corruptDir, hrtfDir, repoRoot } from './files.js';

const run = (...files) => spawnSync(process.execPath, [join(repoRoot, 'scripts/hrtf.js'), ...files], { encoding: 'utf8', timeout: 60000 });

describe('node scripts/hrtf.js', () => {
  it('describes a good file and exits 0', () => {
    const r = run(join(hrtfDir, 'MIT_KEMAR_normal_pinna.sofa'));
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/convention\s+SimpleFreeFieldHRIR 1\.0/);
    expect(r.stdout).toMatch(/directions\s+710\n/);
    expect(r.stdout).toMatch(/taps\s+512\n/);
    expect(r.stdout).toMatch(/sample rate\s+44100 Hz/);
    expect(r.stdout).toMatch(/radius\s+1\.4 m/);
    expect(r.stdout).toMatch(/elevation\s+-40° … 90° — bottom cap missing/);
    expect(r.stdout).toMatch(/Data\.Delay\s+none/);
  });

  it('reports Data.Delay on CIPIC', () => {
    const r = run(join(hrtfDir, 'CIPIC_subject_003_hrir_final_itdInDelayField.sofa'));
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/Data\.Delay\s+applied \(5–26 samples\)/);
  });

  it('a corrupt file next to a good one: the error is printed and the exit code is 1', () => {
    const r = run(join(hrtfDir, 'FHK_HRIR_L2354.sofa'), join(corruptDir, 'fail-issue-163.sofa'));
    expect(r.status).toBe(1);
    expect(r.stdout).toMatch(/directions\s+2354/);
    expect(r.stderr).toMatch(/fail-issue-163\.sofa: REJECTED — .*truncated file/);
  });
});
