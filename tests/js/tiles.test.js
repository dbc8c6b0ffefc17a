// lod.buildTiles on DEMs made here: every tile checked by the independent checker
// (tests/js/tile-checker.js), shared edges, nodata, pins, determinism across worker counts, and bad
// input.
import { readFileSync } from 'node:fs';
import { init } from '../../wasm/node.js';
import { checkTile, checkNeighbours, tileWindow } from './tile-checker.js';
import { terrain, withHoles, geotiffBytes } from './tile-dems.js';

let lod;
beforeAll(async () => {
  lod = await init();
});

async function collect(dem, options) {
  const iterable = lod.buildTiles(dem, options);
  const tiles = [];
  for await (const t of iterable) tiles.push(t);
  return { tiles, info: iterable.info };
}

function checkAll(tiles, dem, info) {
  const problems = [];
  let worstRatio = 1;
  for (const t of tiles) {
    const { problems: p, exact } = checkTile(t, dem, info);
    problems.push(...p);
    if (exact > 0) worstRatio = Math.max(worstRatio, t.geometricError / exact);
  }
  problems.push(...checkNeighbours(tiles));
  return { problems, worstRatio };
}

function expectedTileCount(info) {
  let n = 0;
  for (let l = 0; l <= info.finestLevel; l++) {
    const span = info.tileSize * 2 ** (info.finestLevel - l);
    n += Math.ceil((info.width - 1) / span) * Math.ceil((info.height - 1) / span);
  }
  return n;
}

test('a DEM of 301 x 237 samples (not 2^k + 1) tiles into valid tiles with exact errors and shared edges', async () => {
  const dem = terrain(301, 237, 5, 300);
  const { tiles, info } = await collect(dem, { tileSize: 32, maxError: 0.5, workers: 2 });
  expect(info.finestLevel).toBe(4); // 32 * 2^4 = 512 >= 300
  expect(tiles.length).toBe(expectedTileCount(info));
  const { problems } = checkAll(tiles, dem, info);
  expect(problems).toEqual([]);
  // coarser levels hold fewer triangles
  const perLevel = (l) => tiles.filter((t) => t.level === l).reduce((s, t) => s + t.indices.length / 3, 0);
  expect(perLevel(0)).toBeLessThan(perLevel(2));
  expect(perLevel(2)).toBeLessThan(perLevel(4));
  // clipped east and south tiles exist and are checked like the others
  expect(tiles.some((t) => t.level === 4 && tileWindow(info, 4, t.x, t.y).col1 === 300 && (t.x + 1) * 32 > 300)).toBe(
    true,
  );
});

test('nodata holes, one across tile corners, keep every guarantee on the valid samples', async () => {
  const dem = withHoles(terrain(200, 170, 9, 200), [
    [64, 64, 9],
    [130, 40, 20],
    [10, 160, 12],
    [199, 100, 6],
  ]);
  const { tiles, info } = await collect(dem, { tileSize: 32, maxError: 1, workers: 2 });
  const { problems } = checkAll(tiles, dem, info);
  expect(problems).toEqual([]);
  // the hole at (64, 64) covers a tile corner: its vertex is filled, the same in all four tiles
  const corner = 64 * 200 + 64;
  const heights = tiles
    .filter((t) => t.level === info.finestLevel)
    .flatMap((t) => Array.from(t.samples).flatMap((s, i) => (s === corner ? [t.heights[i]] : [])));
  expect(heights.length).toBe(4);
  expect(new Set(heights).size).toBe(1);
});

test('a real DEM (fixtures/fuji.png, terrain-RGB) from a file path', async () => {
  const path = new URL('../../fixtures/fuji.png', import.meta.url).pathname;
  const { tiles, info } = await collect(path, { tileSize: 128, maxError: 2, workers: 2 });
  const { decode } = await import('fast-png');
  const png = decode(readFileSync(path));
  const heights = new Float32Array(png.width * png.height);
  for (let i = 0; i < heights.length; i++) {
    const k = i * png.channels;
    heights[i] = -10000 + (png.data[k] * 65536 + png.data[k + 1] * 256 + png.data[k + 2]) * 0.1;
  }
  const { problems, worstRatio } = checkAll(
    tiles,
    { width: png.width, height: png.height, heights, noData: null },
    info,
  );
  expect(problems).toEqual([]);
  expect(worstRatio).toBeLessThan(1 + 1e-5);
});

test('tiles do not depend on the worker count; pinned samples stay at every level', async () => {
  const dem = terrain(150, 150, 3, 250);
  const pinned = Uint32Array.from([75 * 150 + 75, 10 * 150 + 64, 64 * 150 + 64]);
  const one = await collect(dem, { tileSize: 32, maxError: 1, workers: 1, pinned });
  const two = await collect(dem, { tileSize: 32, maxError: 1, workers: 2, pinned });
  const key = (t) => `${t.level}/${t.x}/${t.y}`;
  const a = new Map(one.tiles.map((t) => [key(t), t]));
  expect(two.tiles.length).toBe(one.tiles.length);
  for (const t of two.tiles) {
    const u = a.get(key(t));
    expect(Array.from(t.samples)).toEqual(Array.from(u.samples));
    expect(Array.from(t.indices)).toEqual(Array.from(u.indices));
    expect(t.geometricError).toBe(u.geometricError);
  }
  for (const s of pinned)
    for (let l = 0; l <= one.info.finestLevel; l++) {
      const holders = one.tiles.filter((t) => {
        const w = tileWindow(one.info, t.level, t.x, t.y);
        const r = Math.floor(s / 150),
          c = s % 150;
        return t.level === l && c >= w.col0 && c <= w.col1 && r >= w.row0 && r <= w.row1;
      });
      expect(holders.length).toBeGreaterThan(0);
      for (const t of holders) expect(Array.from(t.samples)).toContain(s);
    }
  expect(checkAll(two.tiles, dem, two.info).problems).toEqual([]);
});

test('a GeoTIFF as an ArrayBuffer keeps its georeference and nodata', async () => {
  const base = withHoles(terrain(90, 70, 4, 100), [[40, 30, 5]], -32768);
  const bytes = geotiffBytes(base, { noData: -32768 });
  const { tiles, info } = await collect(bytes, { tileSize: 32, maxError: 1, workers: 1 });
  expect(info.georeference.epsg).toBe(4326);
  expect(info.georeference.origin[0]).toBeCloseTo(138.5, 9);
  expect(info.noData).toBe(-32768);
  expect(checkAll(tiles, base, info).problems).toEqual([]);
});

test('bad input throws an Error naming the item', async () => {
  const run = async (dem, options) => {
    for await (const t of lod.buildTiles(dem, options)) void t;
  };
  await expect(run({ width: 3, height: 3, heights: new Float32Array(8) })).rejects.toThrow(/heights/);
  await expect(run({ width: 3, height: 3, heights: new Float32Array(9) }, { tileSize: 1 })).rejects.toThrow(/tileSize/);
  await expect(run({ width: 3, height: 3, heights: new Float32Array(9) }, { maxError: -1 })).rejects.toThrow(
    /maxError/,
  );
  await expect(run({ width: 3, height: 3, heights: new Float32Array(9) }, { colour: 1 })).rejects.toThrow(
    /unknown option 'colour'/,
  );
  await expect(run(new Uint8Array([1, 2, 3, 4, 5, 6, 7, 8]).buffer)).rejects.toThrow(/neither a GeoTIFF nor a PNG/);
  await expect(run({ width: 3, height: 3, heights: new Float32Array(9) }, { pinned: [100] })).rejects.toThrow(
    /pinned sample 100/,
  );
});

test('an aborted build rejects with the signal reason and the library keeps working', async () => {
  const dem = terrain(257, 257, 2, 300);
  const controller = new AbortController();
  let seen = 0;
  const reason = new Error('stop here');
  await expect(
    (async () => {
      for await (const t of lod.buildTiles(dem, { tileSize: 32, workers: 2, signal: controller.signal })) {
        void t;
        if (++seen === 3) controller.abort(reason);
      }
    })(),
  ).rejects.toBe(reason);
  const { tiles } = await collect(terrain(40, 40, 1, 10), { tileSize: 32, workers: 1 });
  expect(tiles.length).toBe(5);
});
