// The quantized-mesh writer's parts above one tile's bytes (tiles/qm-terrain.js): our tile as a
// quantized mesh in its pyramid (tiles/qm-scheme.js), the flat filler tiles a geodetic pyramid needs
// above our root (clients start from the two zoom-0 tiles and only refine through tiles that
// exist), and layer.json. Availability goes in layer.json and in the metadata of every tenth zoom's
// tiles (tiles/qm-availability.js).

import { ecef } from './frame.js';
import { tileNormals } from './normals.js';
import { METADATA_AVAILABILITY, availableRanges, subtreeAvailable } from './qm-availability.js';

const MAX = 32767;

/** Every zoom's available ranges of the pyramid (layer.json's `available`). */
export const pyramidAvailable = (scheme) => availableRanges(scheme, fillerTiles(scheme));

/**
 * Our tile as a mesh for encodeTerrain: u, v over the tile's nominal square (clipped tiles cover
 * part of it); available: pyramidAvailable(scheme).
 */
export function tileMesh(tile, info, frame, scheme, available) {
  const s = scheme.span(tile.level);
  const col0 = tile.x * s,
    row0 = tile.y * s;
  const n = tile.samples.length;
  const u = new Uint16Array(n),
    v = new Uint16Array(n);
  for (let i = 0; i < n; i++) {
    const sample = tile.samples[i];
    const col = sample % info.width,
      row = Math.floor(sample / info.width);
    u[i] = Math.round((MAX * (col - col0)) / s);
    v[i] = Math.round((MAX * (row0 + s - row)) / s);
  }
  // The DEM's normals (ECEF, pointing away from the Earth's centre), as the GLB writer's.
  const normals = tileNormals(tile, frame, info.width);
  const a = scheme.address(tile.level, tile.x, tile.y);
  const below = subtreeAvailable(available, a.z, a.x, a.y);
  return {
    u,
    v,
    heights: tile.heights,
    indices: tile.indices,
    edges: tile.edges,
    normals,
    // 3d-tiles-renderer takes geometricerror as the tile's error; CesiumJS reads only `available`.
    metadata: below
      ? { geometricerror: tile.geometricError, available: below }
      : { geometricerror: tile.geometricError },
    position: (uq, vq, h) => frame.position(col0 + (uq * s) / MAX, row0 + s - (vq * s) / MAX, h),
  };
}

const FILLER_STEPS = 4; // a 5 x 5 grid, so that a filler bends with the ellipsoid

/**
 * A flat tile on the ellipsoid (height 0) over the geodetic TMS tile z/x/y. Its metadata's
 * geometricerror is `error`, what the flat tile misses of the terrain under it (the error by zoom
 * that clients assume, 77 km / 2^z, is far below a mountain's height at the zooms just above the
 * DEM's: 3d-tiles-renderer then never refined to our root); `available` where its zoom carries
 * availability; available: pyramidAvailable(scheme).
 */
export function fillerMesh(z, x, y, available, error) {
  const size = 180 / 2 ** z;
  const below = subtreeAvailable(available, z, x, y);
  const west = -180 + x * size,
    south = -90 + y * size;
  const k = FILLER_STEPS + 1;
  const u = new Uint16Array(k * k),
    v = new Uint16Array(k * k),
    normals = new Float64Array(3 * k * k);
  const id = (i, j) => j * k + i; // i east, j north
  for (let j = 0; j < k; j++)
    for (let i = 0; i < k; i++) {
      u[id(i, j)] = Math.round((MAX * i) / FILLER_STEPS);
      v[id(i, j)] = Math.round((MAX * j) / FILLER_STEPS);
      const lon = ((west + (size * i) / FILLER_STEPS) * Math.PI) / 180,
        lat = ((south + (size * j) / FILLER_STEPS) * Math.PI) / 180;
      normals.set([Math.cos(lat) * Math.cos(lon), Math.cos(lat) * Math.sin(lon), Math.sin(lat)], 3 * id(i, j));
    }
  const indices = [];
  for (let j = 0; j < FILLER_STEPS; j++)
    for (let i = 0; i < FILLER_STEPS; i++)
      indices.push(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1));
  const line = (f) => Array.from({ length: k }, (_, t) => f(t));
  return {
    u,
    v,
    heights: new Float32Array(k * k),
    indices: Uint32Array.from(indices),
    // the order of our tiles' lists: west and east north to south, south and north west to east
    edges: {
      west: line((t) => id(0, FILLER_STEPS - t)),
      south: line((t) => id(t, 0)),
      east: line((t) => id(FILLER_STEPS, FILLER_STEPS - t)),
      north: line((t) => id(t, FILLER_STEPS)),
    },
    normals,
    metadata: below ? { geometricerror: error, available: below } : { geometricerror: error },
    position: (uq, vq, h) => ecef(west + (uq / MAX) * size, south + (vq / MAX) * size, h),
  };
}

/**
 * The filler tiles of a geodetic pyramid: both zoom-0 tiles and every ancestor of our root, as
 * { z, x, y, over } (over: the DEM lies under it; the other zoom-0 tile has none of it).
 */
export function fillerTiles(scheme) {
  if (scheme.kind !== 'geodetic') return [];
  const root = scheme.address(0, 0, 0);
  const out = [];
  for (let z = 0; z < root.z; z++) {
    const shift = root.z - z;
    if (z === 0) for (const x of [0, 1]) out.push({ z, x, y: 0, over: x === root.x >> shift });
    else out.push({ z, x: root.x >> shift, y: root.y >> shift, over: true });
  }
  if (root.z === 0) out.push({ z: 0, x: 1 - root.x, y: 0, over: false }); // the root is a zoom-0 tile: the other one
  return out;
}

/** [west, south, east, north] in degrees over the DEM's border samples. */
function demBounds(info, frame) {
  let w = Infinity,
    s = Infinity,
    e = -Infinity,
    n = -Infinity;
  const steps = 16;
  const c1 = info.width - 1,
    r1 = info.height - 1;
  for (let i = 0; i <= steps; i++)
    for (const [c, r] of [
      [(c1 * i) / steps, 0],
      [(c1 * i) / steps, r1],
      [0, (r1 * i) / steps],
      [c1, (r1 * i) / steps],
    ]) {
      const [lon, lat] = frame.lonLat(c, r);
      ((w = Math.min(w, lon)), (e = Math.max(e, lon)), (s = Math.min(s, lat)), (n = Math.max(n, lat)));
    }
  return [w, s, e, n];
}

/** layer.json: the pyramid's grid, its availability (one range per zoom of ours, one per filler), extensions. */
export function layerJson(info, frame, scheme) {
  const available = pyramidAvailable(scheme);
  const geodetic = scheme.kind === 'geodetic';
  return {
    tilejson: '2.1.0',
    name: 'restricted-lod terrain',
    description: geodetic
      ? 'Terrain tiles by restricted-lod: EPSG:4326 TMS; the tiles above the DEM root zoom are flat fillers.'
      : "Terrain tiles by restricted-lod in the DEM's own grid (not a global grid: see demGrid and restricted-lod's docs/tiles.md).",
    version: '1.0.0',
    format: 'quantized-mesh-1.0',
    attribution: '',
    scheme: 'tms',
    tiles: ['{z}/{x}/{y}.terrain'],
    // Not a projection any client knows, on purpose: a client that placed these tiles by a global
    // grid would draw them in the wrong place.
    projection: geodetic ? 'EPSG:4326' : 'restricted-lod:dem-grid',
    bounds: demBounds(info, frame),
    minzoom: 0,
    maxzoom: scheme.maxZoom,
    available,
    // The tiles carry availability too (tiles/qm-availability.js): CesiumJS needs one or the other
    // with tiles that have the metadata extension, and reads the tiles' once this is here.
    metadataAvailability: METADATA_AVAILABILITY,
    extensions: ['octvertexnormals', 'metadata'],
    demGrid: {
      kind: scheme.kind,
      rootZoom: scheme.rootZoom,
      width: info.width,
      height: info.height,
      tileSize: info.tileSize,
      levels: info.levels,
      maxError: info.maxError,
      georeference: info.georeference ?? null,
    },
  };
}
