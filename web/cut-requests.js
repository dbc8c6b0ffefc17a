// Cut requests to the worker that holds the hierarchy, coalesced: at most one is in flight. Views that
// come while one is answered replace each other, and only the latest is sent when the answer
// arrives - so the worker never works through a queue of camera positions already left behind, and
// the page shows the newest cut it can get at the rate the worker can give.

export class CutRequests {
  /** onCut(answer, roundTripMs): an answer to the newest request that is still wanted. */
  constructor(onCut) {
    this.onCut = onCut;
    this.worker = null;
    this.inFlight = null; // { id, sentAt, wanted }
    this.pending = null; // the latest request not sent yet
    this.nextId = 0;
  }

  /** Requests go to `worker` from now on; an answer still owed by the previous one never comes. */
  attach(worker) {
    this.worker = worker;
    this.inFlight = null;
    this.#sendPending();
  }

  /** { eye, fovY, viewportHeight, pixelError } or { maxError }. */
  request(params) {
    this.pending = params;
    if (!this.inFlight) this.#sendPending();
  }

  /** Nothing asked for is wanted any more (the page left the cut modes); the answer in flight is dropped. */
  drop() {
    this.pending = null;
    if (this.inFlight) this.inFlight.wanted = false;
  }

  get idle() {
    return !this.inFlight && !this.pending;
  }

  /** A { type: 'cut' } message from the worker. */
  receive(answer) {
    const sent = this.inFlight;
    if (!sent || answer.id !== sent.id) return;
    this.inFlight = null;
    if (sent.wanted) this.onCut(answer, performance.now() - sent.sentAt);
    this.#sendPending();
  }

  #sendPending() {
    if (!this.worker || !this.pending || this.inFlight) return;
    const id = ++this.nextId;
    this.inFlight = { id, sentAt: performance.now(), wanted: true };
    this.worker.postMessage({ type: 'cut', id, ...this.pending });
    this.pending = null;
  }
}
