// Entry of a Web Worker of the pool (wasm/browser.js spawns it as a module worker): the jobs of
// wasm/worker-jobs.js over postMessage, with the library loaded through wasm/browser.js.
import { init } from './browser.js';
import { serveJobs } from './worker-jobs.js';

const onMessage = serveJobs((message, transfer) => self.postMessage(message, transfer), {
  init,
  exit: () => setTimeout(() => self.close(), 10),
});
self.onmessage = (event) => onMessage(event.data);
