// A tileset store over a directory (Node only; the store interface is in tiles/tile-store.js).
// Every file is written under a temporary name and renamed, so a run killed mid-write leaves no
// half-written file, only a temporary that clean() removes.
import { mkdir, open, readFile, readdir, rename, rm, stat, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';

const TEMPORARY = /\.tmp-\d+$/;

async function removeTemporaries(dir) {
  let entries;
  try {
    entries = await readdir(dir, { withFileTypes: true });
  } catch {
    return;
  }
  for (const e of entries) {
    const p = join(dir, e.name);
    if (e.isDirectory()) await removeTemporaries(p);
    else if (TEMPORARY.test(e.name)) await rm(p, { force: true });
  }
}

export function directoryStore(dir) {
  const full = (path) => join(dir, path);
  return {
    async write(path, bytes) {
      const file = full(path);
      await mkdir(dirname(file), { recursive: true });
      const tmp = `${file}.tmp-${process.pid}`;
      await writeFile(tmp, bytes);
      await rename(tmp, file);
    },
    async read(path) {
      try {
        return new Uint8Array(await readFile(full(path)));
      } catch {
        return null;
      }
    },
    async readRange(path, start, length) {
      let handle;
      try {
        handle = await open(full(path), 'r');
      } catch {
        return null;
      }
      try {
        const bytes = new Uint8Array(length);
        const { bytesRead } = await handle.read(bytes, 0, length, start);
        return bytes.subarray(0, bytesRead);
      } finally {
        await handle.close();
      }
    },
    async has(path) {
      try {
        await stat(full(path));
        return true;
      } catch {
        return false;
      }
    },
    async clean() {
      await mkdir(dir, { recursive: true });
      await removeTemporaries(dir);
    },
  };
}
