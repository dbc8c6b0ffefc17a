// What the Node entry knows of its environment, handed down to the features instead of being set
// in module globals: how to start a pool worker and how many, how to read a DEM file by path, and
// how to open a directory as a tileset store. Built by wasm/node.js and by its worker entry.
import { spawnNodeWorker, nodeWorkerCount } from './node-workers.js';
import { fileAccess } from '../tiles/node-files.js';
import { directoryStore } from '../tiles/directory-store.js';

export function nodePlatform() {
  return {
    spawnWorker: () => spawnNodeWorker(),
    workerCount: nodeWorkerCount,
    fileAccess,
    openDirectory: directoryStore,
  };
}
