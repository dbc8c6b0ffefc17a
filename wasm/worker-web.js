// Entry of a Web Worker of the pool (wasm/web-platform.js spawns it as a module worker): the
// library's jobs (wasm/library-jobs.js) over postMessage, with the library loaded through
// wasm/browser.js, from where the spawning thread says (its first message, when it was told a wasmUrl).
import { init } from './browser.js';
import { serveJobs } from './worker-jobs.js';
import { libraryJobs } from './library-jobs.js';

let options = {};
const onMessage = serveJobs((message, transfer) => self.postMessage(message, transfer), {
  init: () => init(options),
  handlers: libraryJobs,
  exit: () => setTimeout(() => self.close(), 10),
});
self.onmessage = (event) => {
  if (event.data?.configure) options = event.data.configure;
  else onMessage(event.data);
};
