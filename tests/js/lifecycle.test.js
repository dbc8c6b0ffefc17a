// Lifetimes and cancellation: `using` (Symbol.dispose), handles freed by the garbage collector with a
// one-time warning, AbortSignal, and a throwing onProgress; the module keeps working after each.
import { jest } from '@jest/globals';
import { init } from '../../wasm/node.js';
import { gridMesh, syntheticTerrain } from '../../lib/terrain.js';

let lod;
const small = gridMesh(33, syntheticTerrain(33, 3));
beforeAll(async () => {
  lod = await init();
});

function expectModuleWorks() {
  const h = lod.buildHierarchy(small.positions, small.indices);
  expect(h.levelCount).toBeGreaterThan(3);
  h.delete();
}

test('Symbol.dispose deletes a Hierarchy and a Triangulation', () => {
  expect(typeof Symbol.dispose).toBe('symbol');
  const h = lod.buildHierarchy(small.positions, small.indices);
  h[Symbol.dispose]();
  expect(() => h.levelCount).toThrow(/Hierarchy: used after delete/);
  h[Symbol.dispose](); // twice is harmless, as delete() is
  const t = new lod.Triangulation(small.positions, small.indices);
  t[Symbol.dispose]();
  expect(() => t.vertexCount).toThrow(/Triangulation: used after delete/);
});

const collect = async () => {
  for (let i = 0; i < 4; i++) {
    global.gc();
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
};

test('handles dropped without delete() are freed by the garbage collector, with one warning', async () => {
  expect(typeof global.gc).toBe('function'); // scripts/test.mjs runs Jest under node --expose-gc
  const warn = jest.spyOn(console, 'warn').mockImplementation(() => {});
  try {
    const terrain = gridMesh(257, syntheticTerrain(257, 5));
    // Leaked builds, each about 5 MiB of heap: without the registry the heap top would climb by that
    // much every time.
    const leak = () => {
      lod.buildHierarchy(terrain.positions, terrain.indices);
      new lod.Triangulation(terrain.positions, terrain.indices);
    };
    leak();
    await collect();
    const top = lod.heapTopBytes();
    for (let i = 0; i < 10; i++) {
      leak();
      await collect();
    }
    expect(lod.heapTopBytes() - top).toBeLessThan(4 * 2 ** 20);
    const messages = warn.mock.calls.map((c) => String(c[0]));
    expect(messages.filter((m) => /a Hierarchy was garbage-collected without delete\(\)/.test(m))).toHaveLength(1);
    expect(messages.filter((m) => /a Triangulation was garbage-collected without delete\(\)/.test(m))).toHaveLength(1);
  } finally {
    warn.mockRestore();
  }
  expectModuleWorks();
});

test('a deleted handle is not freed twice by the collector', async () => {
  const warn = jest.spyOn(console, 'warn').mockImplementation(() => {});
  try {
    (() => {
      const h = lod.buildHierarchy(small.positions, small.indices);
      h.delete();
    })();
    await collect();
    expect(warn).not.toHaveBeenCalled();
  } finally {
    warn.mockRestore();
  }
  expectModuleWorks();
});

describe('cancelling a build', () => {
  afterEach(expectModuleWorks);

  test('an AbortSignal aborted between rounds stops the build with its reason', () => {
    const controller = new AbortController();
    const rounds = [];
    expect(() =>
      lod.buildHierarchy(small.positions, small.indices, {
        signal: controller.signal,
        onProgress: (round) => {
          rounds.push(round);
          if (round === 2) controller.abort();
        },
      }),
    ).toThrow(expect.objectContaining({ name: 'AbortError' }));
    expect(rounds).toEqual([1, 2]);
  });

  test('an already aborted signal throws before building, with the reason given', () => {
    const reason = new Error('user pressed Cancel');
    const signal = AbortSignal.abort(reason);
    expect(() => lod.buildHierarchy(small.positions, small.indices, { signal })).toThrow('user pressed Cancel');
  });

  test('a signal that is not a signal is refused', () => {
    expect(() => lod.buildHierarchy(small.positions, small.indices, { signal: {} })).toThrow(
      /'signal' must be an AbortSignal/,
    );
  });

  test('an onProgress that throws stops the build and its error reaches the caller', () => {
    const error = new Error('progress bar broke');
    expect(() =>
      lod.buildHierarchy(small.positions, small.indices, {
        onProgress: (round) => {
          if (round === 3) throw error;
        },
      }),
    ).toThrow(error);
  });
});
