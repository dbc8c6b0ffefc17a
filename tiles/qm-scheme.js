// Where each of our tiles goes in a quantized-mesh pyramid (docs/tiles.md "quantized-mesh"). The
// format's clients (CesiumJS, 3d-tiles-renderer's QuantizedMeshPlugin) place a tile z/x/y by the
// global grid of layer.json's projection alone; they read no extent from the tiles. So:
//   - 'geodetic': an EPSG:4326 DEM whose root tile is a tile of the global geodetic TMS grid (zoom
//     0 is 2 x 1 tiles of 180 degrees; a zoom-z tile spans 180 / 2^z): our level l is zoom z0 + l,
//     the layout clients expect. The zooms above z0 get flat filler tiles (tiles/quantized-mesh.js).
//   - 'dem-grid': any other georeferenced DEM: zoom = level, x east, y from the south in a 2^l x 2^l
//     grid over the root tile's square, u and v linear in the DEM's own columns and rows. No
//     standard client can place it (layer.json says so in its projection); it is for readers that
//     take the grid from layer.json's `demGrid`.
// A DEM without a georeference is refused: the header's centre, sphere and horizon point are
// positions on the WGS84 ellipsoid.

import { lonLatOf } from './frame.js';
import { TileGrid } from './tile-grid.js';

const isGeographic = (g) => g.epsg === 4326 || (g.geographic && (g.epsg === null || g.epsg === 4326));

/**
 * The global geodetic TMS tile that the root covers exactly, or null: { z0, x0, rowFromNorth }.
 * Sample centres must fall on tile edges (a sample at a tile's west edge is its u = 0).
 */
export function geodeticRoot(georeference, rootCells) {
  if (!georeference?.resolution || !isGeographic(georeference)) return null;
  const [rx, ry] = georeference.resolution;
  if (!(rx > 0 && ry < 0) || Math.abs(rx + ry) > 1e-9 * rx) return null; // square cells, north up
  const rootDeg = rootCells * rx;
  const z0 = Math.round(Math.log2(180 / rootDeg));
  if (z0 < 0 || Math.abs(180 / 2 ** z0 - rootDeg) > 1e-6 * rx) return null;
  // A millionth of a cell: rounding of a tiepoint given at the pixel's corner.
  const onGrid = (value) => (Math.abs(value - Math.round(value)) * rootDeg <= 1e-6 * rx ? Math.round(value) : null);
  const x0 = onGrid((georeference.origin[0] + 180) / rootDeg);
  const rowFromNorth = onGrid((90 - georeference.origin[1]) / rootDeg);
  if (
    x0 === null ||
    rowFromNorth === null ||
    x0 < 0 ||
    x0 >= 2 ** (z0 + 1) ||
    rowFromNorth < 0 ||
    rowFromNorth >= 2 ** z0
  )
    return null;
  return { z0, x0, rowFromNorth };
}

/**
 * The pyramid of a tileset: { kind, rootZoom, maxZoom, address(level, x, y) -> { z, x, y } (TMS,
 * y from the south), path(level, x, y), span(level) (cells along a tile's nominal edge) }.
 */
export function quantizedMeshScheme(info) {
  if (!lonLatOf(info.georeference))
    throw new Error(
      'writeTileset: quantized-mesh places tiles on the WGS84 ellipsoid, and this DEM has no georeference that tiles/frame.js converts (EPSG:4326 or a WGS84 UTM zone); give a georeferenced GeoTIFF or write 3d-tiles',
    );
  const grid = new TileGrid(info);
  const root = geodeticRoot(info.georeference, grid.span(0));
  const z0 = root ? root.z0 : 0;
  const address = (level, x, y) => {
    const z = z0 + level;
    if (!root) return { z, x, y: 2 ** level - 1 - y };
    const s = 2 ** level;
    return { z, x: root.x0 * s + x, y: 2 ** z - 1 - (root.rowFromNorth * s + y) };
  };
  return {
    kind: root ? 'geodetic' : 'dem-grid',
    root,
    rootZoom: z0,
    maxZoom: z0 + grid.finest,
    grid,
    address,
    span: (level) => grid.span(level),
    path(level, x, y) {
      const a = address(level, x, y);
      return `${a.z}/${a.x}/${a.y}.terrain`;
    },
  };
}
