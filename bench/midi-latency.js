// Time from a MIDI message reaching WEBMIDI.js (a fake MIDIInput's onmidimessage) to the head
// source's `orientation` event: WEBMIDI.js parsing + 14-bit decoding + corrections + smoothing.
// Browser delivery (USB → OS → renderer) is not included; it cannot be measured without hardware.
// Usage: node bench/midi-latency.js [messages]   (prints JSON on the last line)

import { WebMidi } from 'webmidi';
import { createHeadSource } from '../src/headtracker/source.js';
import { createFakeMidi } from '../test/headtracker/fakeMidi.js';

const count = Math.max(100, Number(process.argv[2]) || 20000);

async function measure(smoothing) {
  const fake = createFakeMidi({ inputs: ['MrHeadTracker'] });
  const src = createHeadSource({ midi: { requestMIDIAccessFunction: fake.requestMIDIAccessFunction }, smoothing });
  let received = 0;
  src.on('orientation', () => { received++; });
  if (!(await src.select('midi'))) throw new Error('fake MIDI did not start');
  const lat = new Float64Array(count);
  for (let k = 0; k < count; k++) {
    // A slow quaternion yaw sweep, as the firmware sends it: w then z, LSB before MSB.
    const a = (k % 3600) * (Math.PI / 1800) / 2;
    const w = Math.floor(8191 * (Math.cos(a) + 1)), z = Math.floor(8191 * (Math.sin(a) + 1));
    fake.controlChange('MrHeadTracker', 1, 48, w % 128);
    fake.controlChange('MrHeadTracker', 1, 16, w >> 7);
    fake.controlChange('MrHeadTracker', 1, 51, z % 128);
    const before = received;
    const t0 = performance.now();
    fake.controlChange('MrHeadTracker', 1, 19, z >> 7);
    lat[k] = performance.now() - t0;
    if (received !== before + 1) throw new Error('an MSB did not produce exactly one orientation event');
  }
  await src.select('none');
  if (WebMidi.enabled) await WebMidi.disable();
  const sorted = Array.from(lat).sort((x, y) => x - y);
  const q = (p) => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))] * 1000;
  return { smoothing: smoothing !== false, messages: count, medianUs: q(0.5), p99Us: q(0.99), maxUs: q(1) };
}

const results = [await measure(false), await measure(undefined)];
for (const r of results) {
  console.log(`midi → orientation (${r.smoothing ? 'smoothed' : 'raw'}): median ${r.medianUs.toFixed(1)} µs, p99 ${r.p99Us.toFixed(1)} µs, max ${r.maxUs.toFixed(1)} µs over ${r.messages}`);
}
console.log(JSON.stringify({ bench: 'midi-latency', results }));
