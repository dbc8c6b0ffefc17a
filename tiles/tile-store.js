// Where a tileset is written: a directory (Node: tiles/directory-store.js, which the Node platform
// passes down as openDirectory) or memory (memoryStore(), for a page that streams its tiles without a server). A store
// holds files by relative path ('tiles/3/1/2.glb'):
//   write(path, bytes)       the whole file, atomically: never seen half-written
//   read(path)               its bytes, or null when there is none
//   readRange(path, start, length)   part of it, or null
//   has(path)                whether it exists
//   clean()                  drops what an interrupted run may have left half-written
// Keeping node: imports out of this file keeps the browser entry free of them (bundlers refuse them).

/**
 * The store a caller names: a directory path (where openDirectory, the platform's way to open one,
 * exists: Node) or a store object.
 */
export function storeFor(target, where, openDirectory) {
  if (typeof target === 'string') {
    if (!openDirectory)
      throw new TypeError(`${where}: writing a directory needs Node; in a browser pass a store such as memoryStore()`);
    return openDirectory(target);
  }
  if (target && typeof target.write === 'function' && typeof target.read === 'function') return target;
  throw new TypeError(
    `${where}: expected a directory path or a store (memoryStore()), got ${target === null ? 'null' : typeof target}`,
  );
}

/** A store in memory; `files` maps each path to its bytes (a page can serve them to a tile renderer). */
export function memoryStore() {
  const files = new Map();
  return {
    files,
    async write(path, bytes) {
      files.set(path, typeof bytes === 'string' ? new TextEncoder().encode(bytes) : new Uint8Array(bytes));
    },
    async read(path) {
      return files.get(path) ?? null;
    },
    async readRange(path, start, length) {
      const bytes = files.get(path);
      return bytes ? bytes.subarray(start, start + length) : null;
    },
    async has(path) {
      return files.has(path);
    },
    async clean() {},
  };
}
