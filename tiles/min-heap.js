// A binary min-heap of { cost, tie, index, stamp } records, ordered by cost and then by tie: the
// edge rule's removal order, deterministic whatever the insertion order.
const less = (a, b) => a.cost < b.cost || (a.cost === b.cost && a.tie < b.tie);

export class MinHeap {
  #items = [];

  get size() {
    return this.#items.length;
  }

  push(cost, tie, index, stamp) {
    const items = this.#items;
    const item = { cost, tie, index, stamp };
    let i = items.length;
    items.push(item);
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (!less(item, items[parent])) break;
      items[i] = items[parent];
      i = parent;
    }
    items[i] = item;
  }

  pop() {
    const items = this.#items;
    const top = items[0];
    const last = items.pop();
    if (items.length === 0) return top;
    let i = 0;
    const n = items.length;
    for (;;) {
      const l = 2 * i + 1;
      if (l >= n) break;
      const r = l + 1;
      const m = r < n && less(items[r], items[l]) ? r : l;
      if (!less(items[m], last)) break;
      items[i] = items[m];
      i = m;
    }
    items[i] = last;
    return top;
  }
}
