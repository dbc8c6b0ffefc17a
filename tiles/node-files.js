// What tiles/dem-source.js reads of a DEM given as a file path (Node only; wasm/node.js registers it,
// so that the browser entry never reaches a node: import).
import { open, readFile, stat } from 'node:fs/promises';

export const fileAccess = {
  async head(path, length) {
    const handle = await open(path, 'r');
    try {
      const bytes = new Uint8Array(length);
      await handle.read(bytes, 0, length, 0);
      return bytes;
    } finally {
      await handle.close();
    }
  },
  bytes: async (path) => new Uint8Array(await readFile(path)),
  size: async (path) => (await stat(path)).size,
};
