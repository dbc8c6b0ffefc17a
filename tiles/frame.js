// Where a DEM sample sits in the tileset's frame (docs/tiles.md "Frames"):
//   - no georeference (or a CRS this file cannot convert): a local frame, x east = column * dx,
//     y north = -row * dy, z up = height, origin at sample (0, 0) (the north-west corner);
//   - EPSG:4326 (and other geographic WGS84 grids) or a WGS84 UTM zone (EPSG:326zz north, 327zz
//     south): Earth-centred, Earth-fixed (ECEF, WGS84) metres, heights taken as ellipsoidal.
// Each GLB holds positions relative to its tile's centre (float32 keeps them precise) and carries
// that centre as its node's translation; glTF is y-up, so (x, y, z) of the frame is written as
// (x, z, -y), which 3D Tiles clients turn back.

const A = 6378137;
const F = 1 / 298.257223563;
const E2 = F * (2 - F);

export function ecef(lonDeg, latDeg, h) {
  const lon = (lonDeg * Math.PI) / 180;
  const lat = (latDeg * Math.PI) / 180;
  const s = Math.sin(lat);
  const n = A / Math.sqrt(1 - E2 * s * s);
  return [(n + h) * Math.cos(lat) * Math.cos(lon), (n + h) * Math.cos(lat) * Math.sin(lon), (n * (1 - E2) + h) * s];
}

// Inverse transverse Mercator for a WGS84 UTM zone (Snyder, Map Projections: A Working Manual, 1987,
// eq. 8-18 to 8-25): sub-millimetre within a zone.
function utmToLonLat(easting, northing, zone, south) {
  const k0 = 0.9996;
  const ep2 = E2 / (1 - E2);
  const x = easting - 500000;
  const y = south ? northing - 10000000 : northing;
  const m = y / k0;
  const mu = m / (A * (1 - E2 / 4 - (3 * E2 * E2) / 64 - (5 * E2 ** 3) / 256));
  const e1 = (1 - Math.sqrt(1 - E2)) / (1 + Math.sqrt(1 - E2));
  const phi1 =
    mu +
    ((3 * e1) / 2 - (27 * e1 ** 3) / 32) * Math.sin(2 * mu) +
    ((21 * e1 * e1) / 16 - (55 * e1 ** 4) / 32) * Math.sin(4 * mu) +
    ((151 * e1 ** 3) / 96) * Math.sin(6 * mu) +
    ((1097 * e1 ** 4) / 512) * Math.sin(8 * mu);
  const s = Math.sin(phi1),
    c = Math.cos(phi1),
    t = Math.tan(phi1);
  const n1 = A / Math.sqrt(1 - E2 * s * s);
  const t1 = t * t;
  const c1 = ep2 * c * c;
  const r1 = (A * (1 - E2)) / (1 - E2 * s * s) ** 1.5;
  const d = x / (n1 * k0);
  const lat =
    phi1 -
    ((n1 * t) / r1) *
      ((d * d) / 2 -
        ((5 + 3 * t1 + 10 * c1 - 4 * c1 * c1 - 9 * ep2) * d ** 4) / 24 +
        ((61 + 90 * t1 + 298 * c1 + 45 * t1 * t1 - 252 * ep2 - 3 * c1 * c1) * d ** 6) / 720);
  const lon =
    (d -
      ((1 + 2 * t1 + c1) * d ** 3) / 6 +
      ((5 - 2 * c1 + 28 * t1 - 3 * c1 * c1 + 8 * ep2 + 24 * t1 * t1) * d ** 5) / 120) /
    c;
  return [(zone - 1) * 6 - 180 + 3 + (lon * 180) / Math.PI, (lat * 180) / Math.PI];
}

/** The grid's (col, row) to longitude, latitude in degrees, or null if the CRS is not one we convert. */
export function lonLatOf(georeference) {
  if (!georeference?.resolution) return null;
  const { epsg, origin, resolution, geographic } = georeference;
  const grid = (col, row) => [origin[0] + col * resolution[0], origin[1] + row * resolution[1]];
  if (epsg === 4326 || (geographic && (epsg === null || epsg === 4326))) return grid;
  if (epsg >= 32601 && epsg <= 32660) return (c, r) => utmToLonLat(...grid(c, r), epsg - 32600, false);
  if (epsg >= 32701 && epsg <= 32760) return (c, r) => utmToLonLat(...grid(c, r), epsg - 32700, true);
  return null;
}

/**
 * The frame of a tileset: { georeferenced, position(col, row, h) -> [x, y, z], lonLat(col, row) }.
 */
export function tilesetFrame(info) {
  const lonLat = lonLatOf(info.georeference);
  if (lonLat) {
    return {
      georeferenced: true,
      lonLat,
      position: (col, row, h) => {
        const [lon, lat] = lonLat(col, row);
        return ecef(lon, lat, h);
      },
    };
  }
  const [dx, dy] = info.cellSize ?? [1, 1];
  return { georeferenced: false, lonLat: null, position: (col, row, h) => [col * dx, -row * dy, h] };
}
