// Native handles behind the public objects: freed by delete(), by `using` (Symbol.dispose), or, when
// the user forgot both, by the garbage collector (FinalizationRegistry) with a one-time warning.

const warned = new Set();

// Holds the embind handle itself, never the public object, so that the object can be collected.
const registry =
  typeof FinalizationRegistry === 'function'
    ? new FinalizationRegistry(({ handle, kind }) => {
        if (!warned.has(kind)) {
          warned.add(kind);
          console.warn(
            `restricted-lod: a ${kind} was garbage-collected without delete(); its native memory was freed now. Call delete() (or use \`using\`) to free it as soon as you are done.`,
          );
        }
        if (!handle.isDeleted()) handle.delete();
      })
    : null;

/** Owns one embind handle on behalf of `owner` (a Hierarchy or Triangulation). */
export class NativeHandle {
  #handle;
  #kind;
  constructor(owner, handle, kind) {
    this.#handle = handle;
    this.#kind = kind;
    registry?.register(owner, { handle, kind }, this);
  }
  /** The live handle; throws once deleted. */
  get() {
    if (!this.#handle) throw new Error(`${this.#kind}: used after delete()`);
    return this.#handle;
  }
  get deleted() {
    return !this.#handle;
  }
  delete() {
    if (!this.#handle) return;
    registry?.unregister(this);
    this.#handle.delete();
    this.#handle = undefined;
  }
}

/** Adds [Symbol.dispose] (where the runtime has it) calling delete(), for `using x = ...`. */
export function disposable(Class) {
  if (typeof Symbol.dispose === 'symbol')
    Object.defineProperty(Class.prototype, Symbol.dispose, {
      value() {
        this.delete();
      },
      writable: true,
      configurable: true,
    });
  return Class;
}
