#!/usr/bin/env node
// Render time per second of audio: sound only, then the same sound followed by ten minutes of
// silence. If recursive state (NFC filters, reflection low-passes) decayed into subnormal floats,
// the silent stretch would cost more per second than the sound. For the benchmark suite; prints
// one line per case. Usage: node test/extreme/denormal-bench.js [silenceSeconds=600] [--nfc]
import { render, mono, sineFor } from './helpers/kit.js';

const silence = Number(process.argv.find((a) => /^\d+(\.\d+)?$/.test(a)) ?? 600);
const nfc = process.argv.includes('--nfc');
const rate = 48000;
const objects = [mono({ position: { x: 4.2, y: 5, z: 1.6 }, NFC: nfc ? 1 : 0 })];
const settings = { type: '3D', order: 3, imageOrder: 1, nfc };

/** @param {number} seconds @param {number} soundSeconds */
async function timed(seconds, soundSeconds) {
  const t0 = performance.now();
  const out = await render({
    objects, settings, rate, signal: sineFor(440, rate, soundSeconds), bufferSeconds: seconds + 1,
    poses: [{ t: 0, x: 5, y: 5, z: 1.6, yaw: 90 }], duration: seconds,
  });
  const ms = performance.now() - t0;
  let subnormal = 0;
  for (const x of [out.left, out.right]) for (const v of x) if (v !== 0 && Math.abs(v) < 2 ** -126) subnormal++;
  return { ms, perSecond: ms / seconds, subnormal };
}

const sound = await timed(10, 10);
const tail = await timed(10 + silence, 10);
const silentPart = (tail.ms - sound.ms) / silence;
process.stdout.write(`denormal-bench (${settings.type} order ${settings.order}, image order ${settings.imageOrder}, NFC ${nfc ? 'on' : 'off'}, ${rate} Hz)\n`);
process.stdout.write(`  sound only:        ${sound.perSecond.toFixed(2)} ms per audio second\n`);
process.stdout.write(`  ${silence} s of silence: ${silentPart.toFixed(2)} ms per audio second (ratio ${(silentPart / sound.perSecond).toFixed(2)}), `
  + `${tail.subnormal} subnormal output samples\n`);
