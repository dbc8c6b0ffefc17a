// Loads the library as the app's bundler shipped it and makes every call of ./calls.js.
import { init } from 'restricted-lod';
import initOptions from './init-options.js';
import { CALLS } from './calls.js';

export async function runCalls() {
  const lod = await init(initOptions);
  const results = {};
  for (const [name, call] of Object.entries(CALLS)) results[name] = await call(lod);
  return results;
}
