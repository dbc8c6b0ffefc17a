// An index attribute whose contents change length from update to update (a cut for each camera).
// three.js cannot resize an attribute's GPU buffer, and a new attribute per update would leave one
// orphaned GPU buffer per frame for the garbage collector: so the array has spare capacity, each
// update writes only the used part (one bufferSubData), and the draw range says how much is used.
import * as THREE from 'three';

export class GrowableIndex {
  constructor() {
    this.attribute = null;
    this.count = 0;
  }

  /** Copies `indices` in; the caller sets the draw range. */
  set(indices) {
    this.write(indices.length, (array) => array.set(indices));
  }

  /** Lets fill(array) write the first n entries (growing the array by half again when n does not fit). */
  write(n, fill) {
    if (!this.attribute || this.attribute.array.length < n) {
      this.attribute = new THREE.BufferAttribute(new Uint32Array(Math.max(3072, Math.ceil(n * 1.5))), 1);
      this.attribute.setUsage(THREE.DynamicDrawUsage);
    }
    const a = this.attribute;
    fill(a.array);
    a.clearUpdateRanges();
    a.addUpdateRange(0, n);
    a.needsUpdate = true;
    this.count = n;
  }

  /** The used part, as a view (no copy). */
  get array() {
    return this.attribute ? this.attribute.array.subarray(0, this.count) : new Uint32Array(0);
  }
}
