// The app's page: the library on the main thread, then in a module worker written as bundlers
// need it (one expression), and the results in window.__results for the test.
import { runCalls } from './run.js';

function inWorker() {
  const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  return new Promise((resolve, reject) => {
    worker.onmessage = ({ data }) => {
      worker.terminate();
      data.error ? reject(new Error(`worker: ${data.error}`)) : resolve(data.results);
    };
    worker.onerror = (event) => {
      worker.terminate();
      reject(new Error(`worker failed to run: ${event.message || 'no message'}`));
    };
  });
}

async function main() {
  const results = { main: await runCalls(), worker: await inWorker() };
  window.__results = results;
}
main().catch((err) => {
  window.__results = { error: String(err?.stack ?? err) };
});
