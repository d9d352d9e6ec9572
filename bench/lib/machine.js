// What the numbers were measured on.
import os from 'node:os';

/** @param {string} browserVersion @param {string} userAgent */
export function machineInfo(browserVersion, userAgent) {
  const cpus = os.cpus();
  return {
    cpuModel: cpus[0]?.model ?? 'unknown',
    cores: cpus.length,
    cpuMHz: cpus.map((c) => c.speed),
    memoryBytes: os.totalmem(),
    freeMemoryBytes: os.freemem(),
    loadAverage: os.loadavg(),
    os: `${os.type()} ${os.release()} ${os.arch()}`,
    node: process.version,
    browser: browserVersion,
    userAgent,
  };
}
