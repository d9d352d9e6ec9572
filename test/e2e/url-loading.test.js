// The "From URL" field loads a scene or a SOFA file by address; a bad address is reported and
// whatever was loaded stays.
import { describe, it, expect } from 'vitest';
import { useWalkthrough } from './support.js';

const { page, errors, app } = useWalkthrough();
const load = async (url) => { await page.fill('#url-input', url); await page.click('#url-form button'); };

describe('loading by URL', () => {
  it('a SOFA URL replaces the HRTF (parsed in the worker) and names it', async () => {
    await load('/hrtf/MIT_KEMAR_normal_pinna.sofa');
    // Done when the menu names the custom set (the decoder is designed before the switch).
    await expect.poll(() => page.inputValue('#hrtf-select'), { timeout: 30_000 }).toBe('');
    expect(await page.textContent('#hrtf-select option:checked')).toMatch(/Custom: MIT_KEMAR_normal_pinna\.sofa/);
    expect(await page.textContent('#hrtf-info')).toMatch(/KEMAR/);
    expect(await app(() => /** @type {any} */ (window).__walkthrough.app.session.hrirSet.count)).toBe(710);
  });

  it('a scene URL loads the scene, and the scene menu follows', async () => {
    await load('/scenes/ensemble-hall.json');
    await expect.poll(() => page.inputValue('#scene-select'), { timeout: 30_000 }).toBe('scenes/ensemble-hall.json');
    expect(await app(() => /** @type {any} */ (window).__walkthrough.app.scene.room.width)).toBe(20);
  });

  it('a missing address is reported and the current scene stays', async () => {
    await load('/scenes/does-not-exist.json');
    await expect.poll(() => page.textContent('#problems'), { timeout: 10_000 }).toMatch(/Could not load .*(HTTP 404|sent a web page, not a scene file)/);
    expect(await app(() => /** @type {any} */ (window).__walkthrough.app.scene.room.width)).toBe(20);
    expect(errors.filter((e) => !/404/.test(e))).toEqual([]);
  });
});
