// The app's module worker: the same calls as the page, the results posted back.
import { runCalls } from './run.js';

runCalls().then(
  (results) => postMessage({ results }),
  (err) => postMessage({ error: String(err?.stack ?? err) }),
);
