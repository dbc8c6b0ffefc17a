// writeTileset(..., { format: 'quantized-mesh' }): every .terrain file decoded by the tests' own
// decoder (tests/js/qm-decoder.js, from the format's README) and by 3d-tiles-renderer's
// QuantizedMeshLoaderBase, and checked against the tile it came from: vertices back to their DEM
// samples and heights within quantization, the same triangles, edge lists on the tile's sides,
// header bounds and horizon point holding every vertex, the metadata's geometricerror the tile's;
// layer.json's availability naming exactly the files; resume; the 16/32-bit index switch.
import { mkdtempSync, readFileSync, rmSync, existsSync } from 'node:fs';
import { files } from './dir-files.js';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { QuantizedMeshLoaderBase } from '3d-tiles-renderer/core/plugins';
import { init, writeTileset, tileState } from '../../wasm/node.js';
import { encodeTerrain } from '../../tiles/qm-terrain.js';
import { decodeTerrain } from './qm-decoder.js';
import { terrain, withHoles, geotiffBytes } from './tile-dems.js';

let lod;
const work = mkdtempSync(join(tmpdir(), 'rlod-qm-'));
beforeAll(async () => {
  lod = await init();
});
afterAll(() => rmSync(work, { recursive: true, force: true }));

// The global geodetic grid at zoom 10: tiles of 180 / 2^10 degrees. A DEM whose root tile (32-cell
// tiles, 3 levels below it: 256 cells) is one of them: 180 / 2^18 degrees per cell, the north-west
// sample on the corner of tile x 1813, row 310 from the north (near Mount Fuji).
const Z0 = 10,
  X0 = 1813,
  ROW0 = 310;
const STEP = 180 / 2 ** 18;
const alignedAt = { lon: -180 + X0 * (180 / 2 ** Z0), lat: 90 - ROW0 * (180 / 2 ** Z0), step: STEP };

async function collect(dem, options) {
  const iterable = lod.buildTiles(dem, options);
  const tiles = [];
  for await (const t of iterable) tiles.push(t);
  return { tiles, info: iterable.info };
}

async function* replay(tiles) {
  yield* tiles;
}

// WGS84, written here rather than taken from tiles/frame.js.
function ecef(lonDeg, latDeg, h) {
  const a = 6378137,
    f = 1 / 298.257223563,
    e2 = f * (2 - f);
  const lon = (lonDeg * Math.PI) / 180,
    lat = (latDeg * Math.PI) / 180;
  const n = a / Math.sqrt(1 - e2 * Math.sin(lat) ** 2);
  return [
    (n + h) * Math.cos(lat) * Math.cos(lon),
    (n + h) * Math.cos(lat) * Math.sin(lon),
    (n * (1 - e2) + h) * Math.sin(lat),
  ];
}
const RADII = [6378137, 6378137, 6356752.314245179];
const scaled = (p) => p.map((c, k) => c / RADII[k]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * The DEM's own normal at sample (col, row) of height h, written here from docs/tiles.md "Normals":
 * central differences of the four samples around it (one-sided off the DEM or next to nodata),
 * the tangents along the columns and rows taken on the ellipsoid, oriented up.
 */
function demNormal(dem, lonLat, col, row, h) {
  const at = (c, r) => {
    if (c < 0 || r < 0 || c >= dem.width || r >= dem.height) return undefined;
    const v = dem.heights[r * dem.width + c];
    return v === dem.noData || Number.isNaN(v) ? undefined : v;
  };
  const slope = (before, after) =>
    before !== undefined && after !== undefined
      ? (after - before) / 2
      : after !== undefined
        ? after - h
        : before !== undefined
          ? h - before
          : 0;
  const gc = slope(at(col - 1, row), at(col + 1, row)),
    gr = slope(at(col, row - 1), at(col, row + 1));
  const p = (c, r, z) => ecef(...lonLat(c, r), z);
  const [e1, e0, n1, n0] = [
    p(col + 1, row, h + gc),
    p(col - 1, row, h - gc),
    p(col, row - 1, h - gr),
    p(col, row + 1, h + gr),
  ];
  const e = e1.map((x, k) => x - e0[k]),
    n = n1.map((x, k) => x - n0[k]);
  const c = [e[1] * n[2] - e[2] * n[1], e[2] * n[0] - e[0] * n[2], e[0] * n[1] - e[1] * n[0]];
  const sign = dot(c, p(col, row, h)) < 0 ? -1 : 1;
  return c.map((x) => (sign * x) / Math.hypot(...c));
}

/** In the ellipsoid-scaled frame, whether the unit sphere hides `point` from `eye` (points under it count as on it). */
function hidden(eye, point) {
  const m = Math.hypot(...point);
  const p = m < 1 ? point.map((c) => c / m) : point;
  const d = p.map((c, k) => c - eye[k]);
  const t = Math.min(1, Math.max(0, -dot(eye, d) / dot(d, d)));
  const closest = eye.map((c, k) => c + t * d[k]);
  return t < 1 - 1e-9 && dot(closest, closest) < 1 - 1e-9;
}

/** Eyes near the tile and far from it: a hidden horizon point must mean every vertex is hidden. */
function checkHorizon(horizon, positions, random) {
  const dir = scaled(positions[0]).map((c) => c / Math.hypot(...scaled(positions[0])));
  let hiddenCount = 0,
    visibleCount = 0;
  const problems = [];
  for (let i = 0; i < 400; i++) {
    const spread = [0.001, 0.01, 0.05, 0.2, 1][i % 5];
    const e = dir.map((c) => c + spread * (random() * 2 - 1));
    const r = 1 + [1e-5, 1e-4, 1e-3, 0.05, 1][Math.floor(i / 5) % 5];
    const eye = e.map((c) => (c / Math.hypot(...e)) * r);
    if (!hidden(eye, horizon)) {
      visibleCount++;
      continue;
    }
    hiddenCount++;
    const seen = positions.findIndex((p) => !hidden(eye, scaled(p)));
    if (seen >= 0) problems.push(`eye ${eye}: horizon point hidden, vertex ${seen} seen`);
  }
  return { problems, hiddenCount, visibleCount };
}

function seeded(seed) {
  let s = seed >>> 0;
  return () => (s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32;
}

const triangleKeys = (indices, id) => {
  const out = [];
  for (let t = 0; t < indices.length; t += 3) {
    const c = [id(indices[t]), id(indices[t + 1]), id(indices[t + 2])];
    const k = c.reduce((best, x, i) => (x < c[best] ? i : best), 0); // rotate to the least, keeping the winding
    out.push(`${c[k]},${c[(k + 1) % 3]},${c[(k + 2) % 3]}`);
  }
  return out.sort();
};

/**
 * Decodes a written tile both ways and checks it against `tile`. lonLat(col, row): the DEM's
 * georeference; span: cells along the tile's nominal edge. Returns a list of problems.
 */
function checkTerrain(bytes, tile, info, { span, lonLat, random, dem, zoom, maxZoom }) {
  const problems = [];
  const fail = (m) => problems.push(`tile ${tile.level}/${tile.x}/${tile.y}: ${m}`);
  const d = decodeTerrain(bytes);
  // 3d-tiles-renderer's own parser reads the same vertices, triangles and metadata.
  const theirs = new QuantizedMeshLoaderBase().parse(
    bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength),
  );
  if (theirs.indices.length !== d.indices.length || theirs.indices.some((x, i) => x !== d.indices[i]))
    fail('3d-tiles-renderer decodes other indices');
  if (theirs.vertexData.u.some((x, i) => Math.abs(x * 32767 - d.u[i]) > 1e-3))
    fail('3d-tiles-renderer decodes other u');
  if (theirs.extensions.metadata?.json.geometricerror !== d.extensions.metadata?.geometricerror)
    fail('3d-tiles-renderer reads another geometricerror');

  const n = tile.samples.length;
  if (d.vertexCount !== n) fail(`${d.vertexCount} vertices, the tile has ${n}`);
  if (d.wide !== n > 65536) fail('index width');
  const col0 = tile.x * span,
    row0 = tile.y * span;
  // Each decoded vertex back to its sample: the nearest grid point to its (u, v).
  const sampleOf = new Float64Array(d.vertexCount);
  const heightStep = (d.header.maximumHeight - d.header.minimumHeight) / 32767;
  const position = [];
  const index = new Map(Array.from(tile.samples, (s, i) => [s, i]));
  for (let i = 0; i < d.vertexCount; i++) {
    const col = col0 + (d.u[i] * span) / 32767,
      row = row0 + span - (d.v[i] * span) / 32767;
    const c = Math.round(col),
      r = Math.round(row);
    if (Math.abs(col - c) > span / 65534 + 1e-9 || Math.abs(row - r) > span / 65534 + 1e-9)
      fail(`vertex ${i} at column ${col}, row ${row}: not within quantization of a sample`);
    const s = r * info.width + c;
    sampleOf[i] = s;
    const k = index.get(s);
    if (k === undefined) {
      fail(`vertex ${i} is sample ${s}, not a vertex of the tile`);
      continue;
    }
    if (Math.abs(d.heights[i] - tile.heights[k]) > heightStep / 2 + 1e-3)
      fail(`vertex ${i}: height ${d.heights[i]}, the tile's ${tile.heights[k]}`);
    if (!(tile.heights[k] >= d.header.minimumHeight && tile.heights[k] <= d.header.maximumHeight))
      fail(`height ${tile.heights[k]} outside the header's ${d.header.minimumHeight}..${d.header.maximumHeight}`);
    const [lon, lat] = lonLat(col, row);
    position.push(ecef(lon, lat, d.heights[i]));
  }
  if (new Set(sampleOf).size !== n) fail('two decoded vertices on one sample');
  const ours = triangleKeys(tile.indices, (i) => tile.samples[i]);
  const decoded = triangleKeys(d.indices, (i) => sampleOf[i]);
  if (ours.join(';') !== decoded.join(';'))
    fail(`${decoded.length} decoded triangles differ from the tile's ${ours.length}`);
  for (const side of ['west', 'south', 'east', 'north'])
    if (d.edges[side].map((i) => sampleOf[i]).join() !== Array.from(tile.edges[side], (i) => tile.samples[i]).join())
      fail(`the ${side} edge list differs from the tile's`);
  // The edge lists are the vertices on the window's sides (u = 0 is the west edge of every tile).
  const onWest = Array.from({ length: d.vertexCount }, (_, i) => i)
    .filter((i) => d.u[i] === 0)
    .sort((a, b) => sampleOf[a] - sampleOf[b]);
  if (onWest.join() !== d.edges.west.join()) fail('the west list is not the vertices at u = 0');
  const onNorth = Array.from({ length: d.vertexCount }, (_, i) => i)
    .filter((i) => d.v[i] === 32767)
    .sort((a, b) => sampleOf[a] - sampleOf[b]);
  if (onNorth.join() !== d.edges.north.join()) fail('the north list is not the vertices at v = 32767');
  // The bounding sphere holds every vertex; the horizon point hides them all when it is hidden.
  for (const p of position) {
    const r = Math.hypot(
      p[0] - d.header.sphereCenter[0],
      p[1] - d.header.sphereCenter[1],
      p[2] - d.header.sphereCenter[2],
    );
    if (r > d.header.sphereRadius) fail(`a vertex ${r - d.header.sphereRadius} m outside the bounding sphere`);
  }
  if (d.header.sphereRadius > 2 * span * 80 + 1e4)
    fail(`bounding sphere of ${d.header.sphereRadius} m for a tile of ${span} cells`);
  const horizon = checkHorizon(d.header.horizonOcclusionPoint, position, random);
  problems.push(...horizon.problems.slice(0, 3).map((p) => `tile ${tile.level}/${tile.x}/${tile.y}: ${p}`));
  if (d.extensions.metadata?.geometricerror !== tile.geometricError)
    fail(`metadata geometricerror ${d.extensions.metadata?.geometricerror}, the tile's ${tile.geometricError}`);
  // Availability rides only on tiles of zooms that are multiples of metadataAvailability.
  if ((d.extensions.metadata?.available !== undefined) !== (zoom % 10 === 0 && zoom < maxZoom))
    fail(`zoom ${zoom}: available ${JSON.stringify(d.extensions.metadata?.available)}`);
  // Normals: unit vectors pointing up (away from the Earth's centre), each within 1.5 degrees of
  // the DEM's own normal at its sample (oct encoding in two bytes keeps about 1 degree), not the
  // tile's triangles' (those differ between tiles along a shared edge).
  d.extensions.normals.forEach((nv, i) => {
    const p = position[i];
    const col = sampleOf[i] % info.width,
      row = Math.floor(sampleOf[i] / info.width);
    const expected = demNormal(dem, lonLat, col, row, tile.heights[index.get(sampleOf[i])]);
    if (Math.abs(Math.hypot(...nv) - 1) > 1e-6 || dot(nv, p) <= 0) fail(`vertex ${i}: normal ${nv} does not point up`);
    else if (dot(nv, expected) < Math.cos((1.5 * Math.PI) / 180))
      fail(`vertex ${i}: normal ${nv}, the DEM's ${expected}`);
  });
  return { problems, horizon };
}

const grid = (georeference) => (col, row) => [
  georeference.origin[0] + col * georeference.resolution[0],
  georeference.origin[1] + row * georeference.resolution[1],
];

test('an EPSG:4326 DEM aligned on the geodetic grid: zoom 10 + level, every tile decodes to its own vertices, triangles, edges and error', async () => {
  // 201 x 171 samples: the east and south tiles are clipped, and there is a hole of nodata.
  const dem = withHoles(terrain(201, 171, 11, 300), [[60, 90, 6]], -32768);
  const bytes = geotiffBytes(dem, { ...alignedAt, noData: -32768 });
  const { tiles, info } = await collect(bytes, { tileSize: 32, maxError: 1, workers: 2 });
  expect(info.finestLevel).toBe(3);
  const dir = join(work, 'aligned');
  const summary = await writeTileset(replay(tiles), dir, { format: 'quantized-mesh', info });
  expect(summary.complete).toBe(true);
  const layer = JSON.parse(readFileSync(join(dir, 'layer.json'), 'utf8'));
  expect(layer).toMatchObject({
    tilejson: '2.1.0',
    format: 'quantized-mesh-1.0',
    projection: 'EPSG:4326',
    scheme: 'tms',
    minzoom: 0,
    maxzoom: Z0 + 3,
  });
  expect(layer.tiles).toEqual(['{z}/{x}/{y}.terrain']);
  expect(layer.extensions).toEqual(['octvertexnormals', 'metadata']);
  expect(layer.metadataAvailability).toBe(10); // CesiumJS reads availability from the tiles then
  const [w, s, e, n] = layer.bounds;
  expect(w).toBeCloseTo(alignedAt.lon, 9);
  expect(n).toBeCloseTo(alignedAt.lat, 9);
  expect(e).toBeCloseTo(alignedAt.lon + 200 * STEP, 9);
  expect(s).toBeCloseTo(alignedAt.lat - 170 * STEP, 9);

  const random = seeded(7);
  const problems = [];
  let hiddenEyes = 0,
    visibleEyes = 0;
  for (const tile of tiles) {
    const z = Z0 + tile.level,
      span = 32 * 2 ** (3 - tile.level);
    const x = X0 * 2 ** tile.level + tile.x,
      y = 2 ** z - 1 - (ROW0 * 2 ** tile.level + tile.y);
    const file = join(dir, `${z}/${x}/${y}.terrain`);
    expect(existsSync(file)).toBe(true);
    const { problems: p, horizon } = checkTerrain(new Uint8Array(readFileSync(file)), tile, info, {
      span,
      lonLat: grid(info.georeference),
      random,
      dem,
      zoom: z,
      maxZoom: Z0 + 3,
    });
    problems.push(...p);
    hiddenEyes += horizon.hiddenCount;
    visibleEyes += horizon.visibleCount;
  }
  expect(problems).toEqual([]);
  expect(hiddenEyes).toBeGreaterThan(1000); // the horizon check saw both cases, many times
  expect(visibleEyes).toBeGreaterThan(1000);

  // layer.json's availability names exactly the files there: ours, the two zoom-0 fillers and
  // one filler per zoom down to our root's parent, each decoding to a flat tile on the ellipsoid.
  const written = Object.keys(files(dir))
    .filter((f) => f.endsWith('.terrain'))
    .sort();
  const highest = Math.max(
    ...Array.from(dem.heights)
      .filter((h) => h !== -32768)
      .map(Math.abs),
  );
  const listed = [];
  layer.available.forEach((ranges, z) => {
    for (const r of ranges)
      for (let x = r.startX; x <= r.endX; x++)
        for (let y = r.startY; y <= r.endY; y++) listed.push(`${z}/${x}/${y}.terrain`);
  });
  expect(listed.sort()).toEqual(written);
  expect(written.length).toBe(tiles.length + 2 + (Z0 - 1));
  for (let z = 1; z < Z0; z++) {
    const shift = Z0 - z;
    const file = `${z}/${X0 >> shift}/${(2 ** Z0 - 1 - ROW0) >> shift}.terrain`;
    expect(written).toContain(file);
    const filler = decodeTerrain(new Uint8Array(readFileSync(join(dir, file))));
    expect(filler.heights.every((h) => h === 0)).toBe(true);
    expect(Math.max(...filler.u)).toBe(32767);
    // A flat filler's error is what it misses of the terrain: at least the DEM's largest height.
    expect(filler.extensions.metadata.geometricerror).toBeGreaterThanOrEqual(highest);
    expect(filler.extensions.metadata.geometricerror).toBeLessThanOrEqual(
      highest + tiles.find((t) => t.level === 0).geometricError + 1e-3,
    );
  }
  // What the tiles that carry availability say, put together, is layer.json's list: the two zoom-0
  // fillers for zooms 1..10 (each its own half of the world), our root (zoom 10) for 11..13.
  const told = layer.available.map(() => []);
  told[0] = layer.available[0];
  for (const file of written.filter((f) => /^(0|10)\//.test(f))) {
    const [z] = file.split('/').map(Number);
    const metadata = decodeTerrain(new Uint8Array(readFileSync(join(dir, file)))).extensions.metadata;
    if (z === 0 && file === `0/${X0 >> Z0}/0.terrain`) expect(metadata.geometricerror).toBeGreaterThanOrEqual(highest);
    else if (z === 0) expect(metadata.geometricerror).toBe(0); // no DEM under the other half of the world
    metadata.available.forEach((ranges, k) => told[z + k + 1].push(...ranges));
  }
  const cells = (list) =>
    list
      .flatMap((ranges, z) =>
        ranges.flatMap((r) =>
          Array.from(
            { length: (r.endX - r.startX + 1) * (r.endY - r.startY + 1) },
            (_, i) =>
              `${z}/${r.startX + (i % (r.endX - r.startX + 1))}/${r.startY + Math.floor(i / (r.endX - r.startX + 1))}`,
          ),
        ),
      )
      .sort();
  expect(cells(told)).toEqual(cells(layer.available));
});

test('a DEM off the geodetic grid is written in its own grid, under a projection no client misreads', async () => {
  const dem = terrain(150, 97, 5, 200);
  const bytes = geotiffBytes(dem); // 1 arc-second cells at 138.5 E, 35.5 N: not a geodetic tile
  const { tiles, info } = await collect(bytes, { tileSize: 32, maxError: 0.5, workers: 2 });
  const dir = join(work, 'dem-grid');
  await writeTileset(replay(tiles), dir, { format: 'quantized-mesh', info });
  const layer = JSON.parse(readFileSync(join(dir, 'layer.json'), 'utf8'));
  expect(layer.projection).toBe('restricted-lod:dem-grid');
  expect(layer.demGrid).toMatchObject({ kind: 'dem-grid', width: 150, height: 97, tileSize: 32, levels: info.levels });
  const random = seeded(3);
  const problems = [];
  for (const tile of tiles) {
    const file = join(dir, `${tile.level}/${tile.x}/${2 ** tile.level - 1 - tile.y}.terrain`);
    const span = 32 * 2 ** (info.finestLevel - tile.level);
    problems.push(
      ...checkTerrain(new Uint8Array(readFileSync(file)), tile, info, {
        span,
        lonLat: grid(info.georeference),
        random,
        dem,
        zoom: tile.level,
        maxZoom: info.finestLevel,
      }).problems,
    );
  }
  expect(problems).toEqual([]);
  expect(Object.keys(files(dir)).filter((f) => f.endsWith('.terrain'))).toHaveLength(tiles.length); // no fillers
});

test('a DEM without a georeference is refused before any tile is written', async () => {
  const dir = join(work, 'local');
  const tiles = lod.buildTiles(terrain(70, 70, 2, 50), { tileSize: 32, workers: 1 });
  await expect(writeTileset(tiles, dir, { format: 'quantized-mesh' })).rejects.toThrow(/georeference/);
  expect(Object.keys(files(dir)).filter((f) => !f.startsWith('.state'))).toEqual([]);
});

test('a run stopped after the finer levels resumes and ends with the files of one run; layer.json comes last', async () => {
  const bytes = geotiffBytes(terrain(130, 120, 9, 150), alignedAt);
  const one = join(work, 'one-run');
  await writeTileset(lod.buildTiles(bytes, { tileSize: 32, workers: 2 }), one, { format: 'quantized-mesh' });
  const split = join(work, 'split-run');
  const first = await writeTileset(lod.buildTiles(bytes, { tileSize: 32, workers: 2, levels: [1, 3] }), split, {
    format: 'quantized-mesh',
  });
  expect(first.complete).toBe(false);
  expect(existsSync(join(split, 'layer.json'))).toBe(false);
  const second = await writeTileset(
    lod.buildTiles(bytes, { tileSize: 32, workers: 2, resume: tileState(split) }),
    split,
    { format: 'quantized-mesh' },
  );
  expect(second.written).toBe(1); // the root alone
  expect(files(split)).toEqual(files(one));
});

test('indices are 16-bit up to 65536 vertices and 32-bit above, as the format says', () => {
  for (const side of [256, 257]) {
    // 65536 and 66049 vertices
    const k = side;
    const u = new Uint16Array(k * k),
      v = new Uint16Array(k * k);
    const indices = [];
    for (let j = 0; j < k; j++)
      for (let i = 0; i < k; i++)
        ((u[j * k + i] = Math.round((32767 * i) / (k - 1))), (v[j * k + i] = Math.round((32767 * j) / (k - 1))));
    for (let j = 0; j + 1 < k; j++)
      for (let i = 0; i + 1 < k; i++)
        indices.push(j * k + i, j * k + i + 1, (j + 1) * k + i + 1, j * k + i, (j + 1) * k + i + 1, (j + 1) * k + i);
    const line = (f) => Array.from({ length: k }, (_, t) => f(t));
    const bytes = encodeTerrain({
      u,
      v,
      heights: Float32Array.from(u, (x, i) => (i % 7) * 3.5),
      indices: Uint32Array.from(indices),
      edges: {
        west: line((t) => (k - 1 - t) * k),
        south: line((t) => t),
        east: line((t) => (k - 1 - t) * k + k - 1),
        north: line((t) => (k - 1) * k + t),
      },
      normals: null,
      metadata: { geometricerror: 2.5 },
      position: (uq, vq, h) => ecef(138 + uq / 32767 / 100, 35 + vq / 32767 / 100, h),
    });
    const d = decodeTerrain(bytes);
    expect(d.wide).toBe(k * k > 65536);
    expect(d.vertexCount).toBe(k * k);
    expect(d.indices.length).toBe(indices.length);
    // same triangles, through the renumbering by first use
    const pos = (i) => `${d.u[i]},${d.v[i]}`;
    expect(triangleKeys(d.indices, pos).join(';')).toBe(triangleKeys(indices, (i) => `${u[i]},${v[i]}`).join(';'));
    expect(d.extensions.metadata).toEqual({ geometricerror: 2.5 });
    const theirs = new QuantizedMeshLoaderBase().parse(bytes.buffer);
    expect(theirs.indices.length).toBe(indices.length);
  }
});
