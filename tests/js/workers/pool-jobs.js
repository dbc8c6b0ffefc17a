// Small jobs that exercise the worker pool itself (tests/js/worker-pool.test.js): an echo, state
// between calls, a wait that can be interrupted, a job that fails, and the worker's wasm memory.
export const poolJobs = {
  'pool.echo': async (payload) => ({ result: payload }),
  'pool.count': async (payload, { state }) => {
    const n = (state.get('pool.count') ?? 0) + (payload?.add ?? 1);
    state.set('pool.count', n);
    return { result: n };
  },
  'pool.wait': async ({ ms }, { progress }) => {
    progress('waiting');
    await new Promise((resolve) => setTimeout(resolve, ms));
    return { result: ms };
  },
  'pool.fail': async ({ message }) => {
    throw new Error(message);
  },
  'pool.wasmBytes': async (payload, { lod }) => ({ result: lod.memoryBytes() }),
};
