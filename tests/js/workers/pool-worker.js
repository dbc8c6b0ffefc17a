// A worker_threads worker for the pool tests: the library's worker protocol (wasm/worker-jobs.js)
// with the test jobs of pool-jobs.js, the library loaded as the real workers load it.
import { parentPort } from 'node:worker_threads';
import { init } from '../../../wasm/node.js';
import { serveJobs } from '../../../wasm/worker-jobs.js';
import { poolJobs } from './pool-jobs.js';

parentPort.on(
  'message',
  serveJobs((message, transfer) => parentPort.postMessage(message, transfer), {
    init,
    handlers: poolJobs,
    exit: (code) => setTimeout(() => process.exit(code), 10),
  }),
);
