// One error type for everything that can go wrong with an HRTF file, so the UI can show
// `error.message` to the user and keep the last good set, without guessing what kind of failure it was.

export class HrtfError extends Error {
  /**
   * @param {string} message  written for the user: what is wrong with the file
   * @param {{fatal?: boolean}} [options]  fatal: the HDF5 library itself is unusable afterwards
   */
  constructor(message, options = {}) {
    super(message);
    this.name = 'HrtfError';
    this.fatal = Boolean(options.fatal);
  }
}
