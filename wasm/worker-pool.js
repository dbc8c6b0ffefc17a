// A small pool of workers, the same in Node and in browsers: the environment comes in through
// `spawn(i)`, which returns an adapter { post(msg, transfer), terminate(), onMessage(cb), onExit(cb) }
// (the platform's spawnWorker: wasm/node-workers.js for worker_threads, wasm/web-platform.js for Web
// Workers; inThreadAdapter below for no worker at all). Jobs are named by a kind; the worker side
// (wasm/worker-jobs.js) maps each kind to a handler, which may keep state between calls on the same
// worker. The pool knows no kind of job: the features bring theirs (wasm/library-jobs.js).
//
// Protocol: main -> worker { id, kind, payload }; worker -> main { id, progress } while running, then
// { id, result } or { id, error: { message, name, stack } }.

export class WorkerPool {
  #adapters = [];
  #pending = new Map(); // id -> { worker, resolve, reject, onProgress }
  #busy = []; // calls under way per worker
  #queue = []; // run() calls waiting for an idle worker, first in first out
  #nextId = 1;
  #closed = null; // the reason every later call is refused with
  #holders = 0;

  constructor({ size, spawn }) {
    if (!Number.isInteger(size) || size < 1)
      throw new RangeError(`WorkerPool: size must be a positive integer, got ${size}`);
    for (let i = 0; i < size; i++) {
      const adapter = spawn(i);
      adapter.onMessage((message) => this.#receive(message));
      adapter.onExit((why) => this.#stopped(i, why));
      this.#adapters.push(adapter);
      this.#busy.push(0);
    }
  }

  get size() {
    return this.#adapters.length;
  }

  /** Runs `kind` on worker i (its handler may rely on what earlier calls on i left). */
  call(i, kind, payload, { transfer = [], onProgress } = {}) {
    if (this.#closed) return Promise.reject(this.#closed);
    if (!(i >= 0 && i < this.#adapters.length) || !this.#adapters[i])
      return Promise.reject(new Error(`WorkerPool: no worker ${i}`));
    const id = this.#nextId++;
    return new Promise((resolve, reject) => {
      this.#pending.set(id, { worker: i, resolve, reject, onProgress });
      this.#busy[i]++;
      try {
        this.#adapters[i].post({ id, kind, payload }, transfer);
      } catch (error) {
        this.#settle(id, { error });
      }
    });
  }

  /** Runs `kind` on the next idle worker; calls wait in order of arrival. */
  run(kind, payload, options = {}) {
    if (this.#closed) return Promise.reject(this.#closed);
    return new Promise((resolve, reject) => {
      this.#queue.push({ kind, payload, options, resolve, reject });
      this.#dispatch();
    });
  }

  /** Whether close() was called or every worker stopped (then a new pool is needed). */
  get closed() {
    return this.#closed !== null;
  }

  /**
   * A pool kept between uses (a build in workers keeps one for the next): hold() while in use, so
   * that in Node its workers keep the process alive, release() when idle, so that they do not.
   */
  hold() {
    if (this.#holders++ === 0) for (const a of this.#adapters) a?.hold?.();
  }

  release() {
    if (--this.#holders === 0) for (const a of this.#adapters) a?.release?.();
  }

  /** Terminates every worker; every pending and queued call rejects with `reason`. */
  close(reason = new Error('WorkerPool: closed')) {
    if (this.#closed) return;
    this.#closed = reason;
    for (const waiting of this.#queue.splice(0)) waiting.reject(reason);
    for (const [id] of this.#pending) this.#settle(id, { error: reason });
    for (const adapter of this.#adapters) adapter?.terminate();
  }

  #dispatch() {
    while (this.#queue.length) {
      const idle = this.#busy.findIndex((n, i) => n === 0 && this.#adapters[i]);
      if (idle < 0) return;
      const { kind, payload, options, resolve, reject } = this.#queue.shift();
      this.call(idle, kind, payload, options).then(resolve, reject);
    }
  }

  #receive(message) {
    const entry = this.#pending.get(message?.id);
    if (!entry) return;
    if ('progress' in message) {
      try {
        entry.onProgress?.(message.progress);
      } catch {
        // a progress callback's failure is the caller's: the job goes on
      }
      return;
    }
    if (message.error) {
      const error = new Error(message.error.message);
      if (message.error.name) error.name = message.error.name;
      if (message.error.stack) error.workerStack = message.error.stack;
      this.#settle(message.id, { error });
    } else {
      this.#settle(message.id, { result: message.result });
    }
  }

  #settle(id, { result, error }) {
    const entry = this.#pending.get(id);
    if (!entry) return;
    this.#pending.delete(id);
    this.#busy[entry.worker]--;
    if (error) entry.reject(error);
    else entry.resolve(result);
    if (!this.#closed) queueMicrotask(() => this.#dispatch());
  }

  // A worker that exits on its own (crash, out of memory, killed) takes its calls with it; the others
  // go on, and run() no longer picks it.
  #stopped(i, why) {
    if (this.#closed || !this.#adapters[i]) return;
    this.#adapters[i] = null;
    const error = new Error(`worker ${i} stopped: ${why || 'exited'}`);
    for (const [id, entry] of this.#pending) if (entry.worker === i) this.#settle(id, { error });
    if (this.#adapters.every((a) => !a)) {
      this.#closed = new Error(`WorkerPool: every worker stopped (the last: ${why || 'exited'})`);
      for (const waiting of this.#queue.splice(0)) waiting.reject(error);
    }
  }
}

/**
 * An adapter that runs the handlers in the calling thread (workers: 1): the same messages, delivered
 * asynchronously, with nothing transferred. `serve` is serveJobs bound to this thread's library.
 */
export function inThreadAdapter(serve) {
  let toMain = () => {};
  let stopped = false;
  const fromMain = serve((message) => {
    if (!stopped) toMain(message);
  });
  return {
    post: (message) => queueMicrotask(() => !stopped && fromMain(message)),
    terminate: () => {
      stopped = true;
    },
    onMessage: (cb) => {
      toMain = cb;
    },
    onExit: () => {},
  };
}

/** The most workers a pool takes by default, whatever the machine's parallelism. */
export const DEFAULT_MAX_WORKERS = 8;
/** The most workers a caller may ask for (the core numbers the regions of a build in 6 bits). */
export const MAX_WORKERS = 64;

/** The default pool size: the machine's parallelism, at most DEFAULT_MAX_WORKERS. */
export function defaultWorkerCount(available) {
  return Math.max(1, Math.min(DEFAULT_MAX_WORKERS, Math.floor(available) || 1));
}

/** Throws unless `value` (an option 'workers') is an integer from 1 to MAX_WORKERS. */
export function checkWorkerCount(value, where, describe) {
  if (!Number.isInteger(value) || value < 1 || value > MAX_WORKERS)
    throw new RangeError(
      `${where}: option 'workers' must be an integer from 1 to ${MAX_WORKERS}, got ${describe(value)}`,
    );
}
