// The page's workers (web/worker.js). The *current* worker built the mesh on screen and keeps its
// hierarchy, answering cut requests; each load or build runs in a fresh *builder* worker.
// buildHierarchy is synchronous and the progress callback gives the worker no chance to read
// messages, so a cancel message would only be read after the build had finished: cancelling
// terminates the builder instead, which also hands all of its memory back at once, and the current
// worker - the shown mesh, its hierarchy, its cut - is untouched. A builder that fails or dies is
// dropped the same way. When a build is shown, its worker becomes current and the old one is ended.

export class BuildWorkers {
  /**
   * onMessage(data, from): a message from the current worker or the builder ('current' | 'builder').
   * onLost(from, message): that worker failed outside any request (it could not start, or crashed).
   */
  constructor({ onMessage, onLost }) {
    this.onMessage = onMessage;
    this.onLost = onLost;
    this.current = null;
    this.builder = null;
  }

  get building() {
    return this.builder !== null;
  }
  /** A rebuild needs the mesh, which only the current worker has. */
  get canRebuild() {
    return this.current !== null;
  }

  /**
   * Runs a 'load' or 'build' message in a fresh worker, ending any builder still running. A build
   * gets its mesh from the current worker directly, over a channel, without passing the page.
   */
  start(message, transfer = []) {
    this.cancel();
    const worker = this.#spawn();
    this.builder = worker;
    if (message.type === 'build') {
      const { port1, port2 } = new MessageChannel();
      this.current.postMessage({ type: 'send-mesh', port: port1 }, [port1]);
      worker.postMessage({ ...message, port: port2 }, [...transfer, port2]);
    } else {
      worker.postMessage(message, transfer);
    }
  }

  /** Ends the builder, if any; true when there was one. */
  cancel() {
    if (!this.builder) return false;
    this.builder.terminate();
    this.builder = null;
    return true;
  }

  /** The builder's result is on screen: its worker holds the hierarchy from now on. */
  promote() {
    if (!this.builder) return;
    this.current?.terminate();
    this.current = this.builder;
    this.builder = null;
  }

  #spawn() {
    // One expression, as bundlers need it to bundle the worker with its imports (Vite, webpack):
    // a URL kept in a variable ships web/worker.js as a raw copy whose imports do not resolve.
    const worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    const role = () => (worker === this.builder ? 'builder' : worker === this.current ? 'current' : null);
    worker.onmessage = ({ data }) => {
      const from = role();
      if (from) this.onMessage(data, from); // else a worker already ended: its last words are stale
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const from = role();
      worker.terminate();
      if (from === 'builder') this.builder = null;
      if (from === 'current') this.current = null;
      if (from) this.onLost(from, event.message || 'the worker stopped');
    };
    return worker;
  }
}
