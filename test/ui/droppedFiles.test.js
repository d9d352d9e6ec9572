import { describe, it, expect } from 'vitest';
import { matchDroppedFile, splitDropped } from '../../src/ui/droppedFiles.js';

describe('dropped scene files', () => {
  const files = [
    { name: 'scene.json', type: 'application/json' },
    { name: 'noise.ogg', type: 'audio/ogg', webkitRelativePath: 'demo/sounds/noise.ogg' },
    { name: 'oktava1.ogg', type: 'audio/ogg' },
  ];

  it('separates the scene JSON from the audio', () => {
    const { json, audio } = splitDropped(files);
    expect(json.map((f) => f.name)).toEqual(['scene.json']);
    expect(audio.map((f) => f.name)).toEqual(['noise.ogg', 'oktava1.ogg']);
  });

  it('matches by relative path, then by name, else reports nothing', () => {
    expect(matchDroppedFile('sounds/noise.ogg', files)?.name).toBe('noise.ogg');
    expect(matchDroppedFile('./other/dir/oktava1.ogg', files)?.name).toBe('oktava1.ogg');
    expect(matchDroppedFile('sounds\\oktava1.ogg', files)?.name).toBe('oktava1.ogg');
    expect(matchDroppedFile('missing.wav', files)).toBeNull();
  });
});
