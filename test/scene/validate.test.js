import { describe, it, expect } from 'vitest';
import { validateScene } from '../../src/scene/validate.js';
import { parseScene } from '../../src/scene/parse.js';
import { validSceneValue, toText } from './scene-builder.js';

/**
 * Validate the builder's scene after `change` has edited it.
 * @param {(scene: any[]) => void} change
 */
function check(change, options = {}) {
  const value = validSceneValue();
  change(value);
  return validateScene(value, options);
}

/** the problems of one severity */
const errorsOf = (r) => r.problems.filter((p) => p.severity === 'error');
const warningsOf = (r) => r.problems.filter((p) => p.severity === 'warning');

/**
 * Expect exactly one error, at `path`, whose message contains `text`.
 * @param {(scene: any[]) => void} change
 */
function expectError(change, path, text) {
  const r = check(change);
  expect(r.ok).toBe(false);
  expect(r.scene).toBeNull();
  expect(errorsOf(r)).toEqual([expect.objectContaining({ path, severity: 'error', message: expect.stringContaining(text) })]);
}

/** Expect the scene to stay valid with exactly one warning at `path`. */
function expectWarning(change, path, text) {
  const r = check(change);
  expect(errorsOf(r)).toEqual([]);
  expect(r.ok).toBe(true);
  expect(warningsOf(r)).toEqual([expect.objectContaining({ path, message: expect.stringContaining(text) })]);
  return r;
}

describe('the builder scene', () => {
  it('is valid with no problems, and keeps what it says', () => {
    const r = check(() => {});
    expect(r.problems).toEqual([]);
    expect(r.ok).toBe(true);
    const [mono, array] = r.scene.objects;
    expect(r.scene.room).toEqual({ width: 6, length: 8, height: 3, listenerStart: { x: 3, y: 1, z: 1.7 }, listenerYaw: 90 });
    expect(mono).toMatchObject({ id: 'obj1', nfc: false, directivity: 0.7, distGain: { a: 1.2, g0: 0.8 }, url: 'sounds/violin.wav' });
    // speakerK -> channel C in the file means 0-based C-1
    expect(array).toMatchObject({ id: 'obj2', rotation: 45, nfc: true, channelMapping: [1, 0, 3, 2] });
  });
});

describe('top level', () => {
  it('must be an array', () => {
    for (const value of [{ type: 'room' }, 'x', 3, null, undefined]) {
      const r = validateScene(value);
      expect(r.ok).toBe(false);
      expect(r.problems[0]).toMatchObject({ path: '', severity: 'error' });
      expect(r.problems[0].message).toContain('the top level must be an array');
    }
  });
  it('an object with numeric-string keys is refused with a clear reason', () => {
    const asObject = Object.fromEntries(validSceneValue().map((o, i) => [String(i), o]));
    const r = validateScene(asObject);
    expect(r.ok).toBe(false);
    expect(r.problems[0].message).toContain('numeric keys');
  });
  it('elements must be objects with a type', () => {
    expectError((s) => s.push(7), '[3]', 'expected an object');
    expectError((s) => delete s[1].type, '[1].type', 'missing required field "type"');
    expectError((s) => { s[1].type = 5; }, '[1].type', 'expected a string');
  });
});

describe('exactly one room', () => {
  it('no room is an error', () => expectError((s) => s.shift(), '', 'no room'));
  it('a second room is an error naming the first', () => {
    expectError((s) => s.push({ ...s[0] }), '[3]', 'the first is [0]');
  });
});

describe('room fields', () => {
  for (const key of ['width', 'length', 'height']) {
    it(`${key} must be a finite number > 0`, () => {
      expectError((s) => { s[0][key] = 0; }, `[0].${key}`, 'expected a number > 0, got 0');
      expectError((s) => { s[0][key] = -2; }, `[0].${key}`, 'expected a number > 0, got -2');
      expectError((s) => { s[0][key] = '4'; }, `[0].${key}`, 'expected a finite number, got "4" (a string: remove the quotes)');
      expectError((s) => { s[0][key] = Infinity; }, `[0].${key}`, 'expected a finite number');
      expectError((s) => delete s[0][key], `[0].${key}`, `missing required field "${key}"`);
    });
  }
  it('listenerStart needs x and y; z and listenerYaw default', () => {
    expectError((s) => delete s[0].listenerStart.y, '[0].listenerStart.y', 'missing required field "y"');
    expectError((s) => { s[0].listenerStart = [3, 1]; }, '[0].listenerStart', 'expected an object');
    const r = check((s) => { delete s[0].listenerStart.z; });
    expect(r.scene.room.listenerStart.z).toBe(1.6);
    expectError((s) => { s[0].listenerYaw = 'north'; }, '[0].listenerYaw', 'expected a finite number');
  });
});

describe('positions', () => {
  it('x and y are required and finite, z is optional', () => {
    expectError((s) => { s[1].position.z = '1m'; }, '[1].position.z', 'expected a finite number, got "1m"');
    expectError((s) => { s[1].position.x = null; }, '[1].position.x', 'expected a finite number, got null');
    expectError((s) => delete s[2].center.x, '[2].center.x', 'missing required field "x"');
    expectError((s) => delete s[1].position, '[1].position', 'missing required field "position"');
    const r = check((s) => { delete s[1].position.z; delete s[2].center.z; });
    expect(r.scene.objects[0].position.z).toBe(1.6);
    expect(r.scene.objects[1].center.z).toBe(1.6);
  });
});

describe('object fields', () => {
  it('directivity γ within [0, 1]', () => {
    expectError((s) => { s[1].directivity = 1.5; }, '[1].directivity', 'expected a number in [0, 1], got 1.5');
    expectError((s) => { s[2].directivity = -0.1; }, '[2].directivity', 'expected a number in [0, 1], got -0.1');
    expect(check((s) => { s[1].directivity = 0; s[2].directivity = 1; }).ok).toBe(true);
  });
  it('distGain.a > 0 and g0 >= 0', () => {
    expectError((s) => { s[1].distGain.a = 0; }, '[1].distGain.a', 'expected a number > 0, got 0');
    expectError((s) => { s[2].distGain.g0 = -1; }, '[2].distGain.g0', 'expected a number >= 0, got -1');
    expectError((s) => { s[1].distGain = 1.4; }, '[1].distGain', 'expected an object');
  });
  it('a partial distGain takes the rest from the type default', () => {
    const r = check((s) => { s[1].distGain = { a: 2 }; s[2].distGain = { a: 3 }; });
    expect(r.scene.objects[0].distGain).toEqual({ a: 2, g0: 1 });
    expect(r.scene.objects[1].distGain).toEqual({ a: 3, g0: 0 });
  });
  it('gain >= 0', () => {
    expectError((s) => { s[1].gain = -0.5; }, '[1].gain', 'expected a number >= 0, got -0.5');
    expectError((s) => { s[2].gain = '-6dB'; }, '[2].gain', 'without quotes or units');
  });
  it('NFC is 0, 1, true or false', () => {
    for (const [written, meant] of [[0, false], [1, true], [true, true], [false, false]]) {
      expect(check((s) => { s[1].NFC = written; }).scene.objects[0].nfc).toBe(meant);
    }
    for (const bad of [2, 'yes', null, 0.5]) {
      expectError((s) => { s[1].NFC = bad; }, '[1].NFC', 'expected 0, 1, true or false');
    }
  });
  it('file is present and a non-empty string', () => {
    expectError((s) => delete s[1].file, '[1].file', 'missing required field "file"');
    expectError((s) => { s[2].file = ''; }, '[2].file', 'expected a non-empty string');
    expectError((s) => { s[2].file = '   '; }, '[2].file', 'expected a non-empty string');
    expectError((s) => { s[1].file = ['a.wav']; }, '[1].file', 'got an array of 1');
  });
  it('url resolves file against baseUrl, or is the file as written', () => {
    const r = check(() => {}, { baseUrl: 'https://host.example/scenes/hall/scene.json' });
    expect(r.scene.objects[0].url).toBe('https://host.example/scenes/hall/sounds/violin.wav');
    const abs = check((s) => { s[1].file = '/audio/a.wav'; s[2].file = 'https://cdn.example/b.ogg'; },
      { baseUrl: 'https://host.example/scenes/scene.json' });
    expect(abs.scene.objects.map((o) => o.url)).toEqual(['https://host.example/audio/a.wav', 'https://cdn.example/b.ogg']);
    expect(check(() => {}).scene.objects[1].url).toBe('sounds/main.wav');
  });
  it('a baseUrl that cannot be resolved against is an error on each file', () => {
    const r = check(() => {}, { baseUrl: 'not a url' });
    expect(errorsOf(r).map((p) => p.path)).toEqual(['[1].file', '[2].file']);
  });
  it('centerDistance > 0', () => {
    expectError((s) => { s[2].centerDistance = 0; }, '[2].centerDistance', 'expected a number > 0, got 0');
  });
  it('names are strings, defaulting to "<type> <index>"', () => {
    expectError((s) => { s[1].name = 3; }, '[1].name', 'expected a string, got 3');
    const r = check((s) => { delete s[1].name; delete s[2].name; });
    expect(r.scene.objects.map((o) => o.name)).toEqual(['mono 1', 'fourChannelArray 2']);
    const blank = check((s) => { s[1].name = ''; s[2].name = '   '; });
    expect(blank.scene.objects.map((o) => o.name)).toEqual(['mono 1', 'fourChannelArray 2']);
  });
  it('ids are obj<index in the file>, counting skipped objects', () => {
    const r = check((s) => { s.splice(1, 0, { type: 'speaker' }); });
    expect(r.scene.objects.map((o) => o.id)).toEqual(['obj2', 'obj3']);
  });
});

describe('channelMapping', () => {
  const set = (m) => (s) => { s[2].channelMapping = m; };
  it('needs speaker1..speaker4', () => {
    expectError(set({ speaker1: 1, speaker2: 2, speaker4: 4 }), '[2].channelMapping.speaker3', 'missing "speaker3"');
  });
  it('must be a permutation of 1..4', () => {
    expectError(set({ speaker1: 1, speaker2: 1, speaker3: 3, speaker4: 4 }), '[2].channelMapping.speaker2',
      'channel 1 feeds both speaker1 and speaker2');
    expectError(set({ speaker1: 0, speaker2: 1, speaker3: 2, speaker4: 3 }), '[2].channelMapping.speaker1',
      'channels count from 1');
    expectError(set({ speaker1: 1.5, speaker2: 2, speaker3: 3, speaker4: 4 }), '[2].channelMapping.speaker1',
      'expected a channel number 1, 2, 3 or 4, got 1.5');
    expectError(set([1, 2, 3, 4]), '[2].channelMapping', 'expected an object');
  });
  it('normalises to 0-based channels for speaker1..speaker4', () => {
    const r = check(set({ speaker4: 1, speaker3: 2, speaker2: 3, speaker1: 4 }));
    expect(r.scene.objects[1].channelMapping).toEqual([3, 2, 1, 0]);
    expect(check((s) => delete s[2].channelMapping).scene.objects[1].channelMapping).toEqual([0, 1, 2, 3]);
  });
});

describe('warnings do not fail the scene', () => {
  it('unknown type: the object is skipped, with a suggestion', () => {
    const r = expectWarning((s) => { s[1].type = 'Mono'; }, '[1].type', 'unknown type "Mono": object skipped; did you mean "mono"?');
    expect(r.scene.objects.map((o) => o.type)).toEqual(['fourChannelArray']);
  });
  it('unknown fields list the known ones', () => {
    const r = expectWarning((s) => { s[1].colour = 'red'; }, '[1].colour', 'unknown field "colour" ignored');
    expect(warningsOf(r)[0].message).toContain('type, name, position, gain, NFC, orientation, directivity, distGain, file');
    expectWarning((s) => { s[1].nfc = 1; }, '[1].nfc', 'did you mean "NFC"?');
    expectWarning((s) => { s[2].position = { x: 1, y: 1 }; }, '[2].position', 'did you mean "center"?');
  });
  it('a mono object outside the room', () => {
    expectWarning((s) => { s[1].position.x = 7; }, '[1].position', 'x = 7 > width 6');
    expectWarning((s) => { s[1].position.z = -1; }, '[1].position', 'z = -1 < 0');
  });
  it('array speakers outside the room at centerDistance, though the centre is inside', () => {
    // centre 0.2 m from the wall x = 6, capsules 0.3 m out, rotation 0: speaker1 points at +x.
    const r = expectWarning((s) => { Object.assign(s[2], { center: { x: 5.8, y: 4 }, orientation: { azim: 0 } }); },
      '[2].center', '1 of the 4 speakers');
    expect(warningsOf(r)[0].message).toContain('speaker1 (x = 6.1 > width 6)');
  });
  it('a capsule exactly on a wall is inside', () => {
    expect(check((s) => { Object.assign(s[2], { center: { x: 5.7, y: 4 }, orientation: { azim: 0 } }); }).problems).toEqual([]);
  });
  it('listenerStart outside the room, also through the default ear height', () => {
    expectWarning((s) => { s[0].listenerStart.y = 9; }, '[0].listenerStart', 'outside the room: y = 9 > length 8');
    expectWarning((s) => { s[0].height = 1.5; delete s[0].listenerStart.z; s[1].position.z = 1; s[2].center.z = 1; },
      '[0].listenerStart', 'z = 1.6 > height 1.5');
  });
  it('absurd but renderable values', () => {
    expectWarning((s) => { s[0].width = 2000; }, '[0].width', 'over 1000 m');
    expectWarning((s) => { s[1].distGain.a = 5; }, '[1].distGain.a', '30.1 dB per doubling');
    expectWarning((s) => { s[2].distGain.g0 = 2; }, '[2].distGain.g0', 'g0 = 2 > 1');
    expectWarning((s) => { s[1].gain = 100; }, '[1].gain', '+40.0 dB');
  });
  it('an array orientation with elev: elev is ignored', () => {
    expectWarning((s) => { s[2].orientation.elev = 30; }, '[2].orientation.elev', 'elev ignored');
  });
  it('two objects with the same name', () => {
    expectWarning((s) => { s[2].name = 'Violin'; }, '[2].name', 'also used by [1]');
  });
});

describe('all problems at once', () => {
  it('reports every bad field of every object in one result', () => {
    const r = check((s) => {
      s[0].width = -1;
      s[1].position.z = '1m';
      s[1].gain = -1;
      s[2].directivity = 2;
      s[2].channelMapping.speaker4 = 1;
      s[2].extra = true;
    });
    expect(r.ok).toBe(false);
    expect(errorsOf(r).map((p) => p.path)).toEqual([
      '[0].width', '[1].position.z', '[1].gain', '[2].directivity', '[2].channelMapping.speaker4',
    ]);
    expect(warningsOf(r).map((p) => p.path)).toEqual(['[2].extra']);
  });

  it('through parseScene, problems carry the line and column of the bad value', () => {
    const value = validSceneValue();
    value[1].position.z = '1m';
    const text = toText(value);
    const r = parseScene(text);
    const lines = text.split('\n');
    const line = lines.findIndex((l) => l.includes('"1m"')) + 1;
    expect(r.problems).toEqual([{
      path: '[1].position.z', severity: 'error', message: expect.stringContaining('expected a finite number, got "1m"'),
      line, column: lines[line - 1].indexOf('"1m"') + 1,
    }]);
  });

  it('a missing field points at the object that lacks it', () => {
    const value = validSceneValue();
    delete value[2].file;
    const text = toText(value);
    const r = parseScene(text);
    const line = text.split('\n').findIndex((l) => l.includes('"fourChannelArray"')) ; // the "{" is one line above
    expect(r.problems[0]).toMatchObject({ path: '[2].file', line, column: 3 });
  });

  it('syntax errors and validation problems arrive together in file order', () => {
    const text = '[{"type": "room", "width": 1, "length": 1, "height": 1, "listenerStart": {"x": 0, "y": 0},},\n' +
      ' {"type": "mono", "position": {"x": 0, "y": 0}, "gain": -1, "file": "a.wav"}]';
    const r = parseScene(text);
    expect(r.ok).toBe(false);
    // the listener (z = 1.6 m by default) is above the 1 m ceiling: a warning before the comma
    expect(r.problems.map((p) => [p.line, p.path, p.severity])).toEqual([
      [1, '[0].listenerStart', 'warning'], [1, '[0]', 'error'], [2, '[1].gain', 'error']]);
    expect(r.problems[0].column).toBe(text.indexOf('{"x": 0') + 1);
    expect(r.problems[1].column).toBe(text.indexOf('},}') + 2);
  });
});
