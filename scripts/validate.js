#!/usr/bin/env node
// Checks scene files from the command line, the way the app would read them, and also what only
// a local check can see: that every referenced audio file exists next to the scene, and, for WAV
// files, that it has the channels the object needs.
// Exit status: 0 every file is valid, 1 some file has errors, 2 the command line is wrong.

import { closeSync, openSync, readFileSync, readSync, statSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import { parseSceneText } from '../src/scene/parse.js';
import { formatProblem } from '../src/scene/format.js';

const USAGE = `usage: node scripts/validate.js FILE...      (or: npm run validate -- FILE...)

Checks Walkthrough scene files (JSON; format in docs/scene-format.md): syntax with line and column,
every field, and that each referenced audio file exists relative to the scene file.
Exit status: 0 all files valid (warnings allowed), 1 a file has errors, 2 usage error.`;

/**
 * @param {string[]} args
 * @returns {number} exit status
 */
function main(args) {
  const files = [];
  let optionsEnded = false;
  for (const arg of args) {
    if (!optionsEnded && arg === '--') {
      optionsEnded = true;
    } else if (!optionsEnded && (arg === '-h' || arg === '--help')) {
      process.stdout.write(USAGE + '\n');
      return 0;
    } else if (!optionsEnded && arg.startsWith('-') && arg !== '-') {
      process.stderr.write(`validate: unknown option ${arg}\n\n${USAGE}\n`);
      return 2;
    } else {
      files.push(arg);
    }
  }
  if (files.length === 0) {
    process.stderr.write(`validate: no scene file given\n\n${USAGE}\n`);
    return 2;
  }
  let failed = false;
  for (const file of files) {
    if (!checkFile(file)) failed = true;
  }
  return failed ? 1 : 0;
}

/**
 * @param {string} file  as typed by the user (and shown back in that form)
 * @returns {boolean} valid
 */
function checkFile(file) {
  let text;
  try {
    text = readFileSync(file, 'utf8');
  } catch (err) {
    process.stdout.write(`${file}: error: cannot read the file: ${readError(err)}\n`);
    return false;
  }
  const baseUrl = pathToFileURL(resolve(file)).href;
  const { result, locate } = parseSceneText(text, { baseUrl });
  const problems = [...result.problems];
  if (result.ok) problems.push(...checkAudioFiles(result.scene, locate));
  const errors = problems.filter((p) => p.severity === 'error').length;
  const warnings = problems.length - errors;
  const lines = problems.map((p) => '  ' + formatProblem(p, file));
  if (errors === 0 && result.ok) {
    const objects = result.scene.objects.length;
    const speakers = result.scene.objects.reduce((n, o) => n + (o.type === 'mono' ? 1 : 4), 0);
    const warned = warnings ? `, ${warnings} warning${warnings === 1 ? '' : 's'}` : '';
    process.stdout.write(`OK ${file}: ${objects} object${objects === 1 ? '' : 's'}, ` +
      `${speakers} virtual speaker${speakers === 1 ? '' : 's'}${warned}\n`);
    if (lines.length) process.stdout.write(lines.join('\n') + '\n');
    return true;
  }
  process.stdout.write(`FAIL ${file}: ${errors} error${errors === 1 ? '' : 's'}, ${warnings} warning${warnings === 1 ? '' : 's'}\n`);
  process.stdout.write(lines.join('\n') + '\n');
  return false;
}

/**
 * @param {unknown} err
 * @returns {string}
 */
function readError(err) {
  const code = /** @type {{code?:string}} */ (err)?.code;
  if (code === 'ENOENT') return 'no such file';
  if (code === 'EISDIR') return 'it is a directory';
  if (code === 'EACCES') return 'permission denied';
  return err instanceof Error ? err.message : String(err);
}

/**
 * @param {import('../src/scene/types.js').Scene} scene
 * @param {(path:string) => ({line:number, column:number}|undefined)} locate
 * @returns {import('../src/scene/types.js').Problem[]}
 */
function checkAudioFiles(scene, locate) {
  /** @type {import('../src/scene/types.js').Problem[]} */
  const problems = [];
  for (const object of scene.objects) {
    // ids are `obj<index in the file>` (src/scene/types.js), which gives back the JSON path.
    const path = `[${object.id.slice(3)}].file`;
    /** @param {'error'|'warning'} severity @param {string} message */
    const add = (severity, message) => problems.push({ path, message, severity, ...locate(path) });
    const url = new URL(object.url);
    if (url.protocol !== 'file:') {
      add('warning', `${JSON.stringify(object.file)} is not a local file (${url.protocol}): not checked`);
      continue;
    }
    const local = fileURLToPath(url);
    let stat;
    try {
      stat = statSync(local);
    } catch {
      add('error', `audio file not found: ${local} (${JSON.stringify(object.file)} relative to the scene file)`);
      continue;
    }
    if (!stat.isFile()) {
      add('error', `${local} is not a file`);
      continue;
    }
    const channels = /\.wav$/i.test(local) ? wavChannels(local) : null;
    if (channels === null) continue;
    const needed = object.type === 'mono' ? 1 : 4;
    if (channels < needed) {
      add('error', `${object.file} has ${channels} channel${channels === 1 ? '' : 's'}; a ${object.type} needs ${needed}`);
    } else if (channels > needed) {
      add('warning', `${object.file} has ${channels} channels; a ${object.type} expects ${needed}`);
    }
  }
  return problems;
}

/**
 * Channel count from a RIFF/WAVE header, or null when the header cannot be read (then the app's
 * decoder is the judge).
 * @param {string} file
 * @returns {number|null}
 */
function wavChannels(file) {
  const header = Buffer.alloc(65536);
  let length;
  let fd;
  try {
    fd = openSync(file, 'r');
    length = readSync(fd, header, 0, header.length, 0);
  } catch {
    return null;
  } finally {
    if (fd !== undefined) closeSync(fd);
  }
  if (length < 12 || header.toString('latin1', 0, 4) !== 'RIFF' || header.toString('latin1', 8, 12) !== 'WAVE') return null;
  let at = 12;
  while (at + 8 <= length) {
    const id = header.toString('latin1', at, at + 4);
    const size = header.readUInt32LE(at + 4);
    if (id === 'fmt ' && at + 12 <= length) return header.readUInt16LE(at + 10);
    at += 8 + size + (size % 2);
  }
  return null;
}

process.exitCode = main(process.argv.slice(2));
