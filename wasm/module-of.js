// The Emscripten module behind each API object (wasm/api.js registers it), for the library's own
// jobs in workers (wasm/region-jobs.js), out of the API object's own keys.
const modules = new WeakMap();

export function registerModule(api, Module) {
  modules.set(api, Module);
}

export function moduleOf(api) {
  return modules.get(api);
}
