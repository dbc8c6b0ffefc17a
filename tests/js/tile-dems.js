// DEMs for the tile tests, made here so that none is committed: generated terrains of any size
// (lib/terrain.js), holes of nodata, and GeoTIFFs written with the geotiff package.
import { writeArrayBuffer } from 'geotiff';
import { syntheticTerrain } from '../../lib/terrain.js';

/** A width x height terrain (row 0 north), cut from a square generated one. */
export function terrain(width, height, seed = 1, maxHeight = 400) {
  const size = Math.max(width, height);
  const square = syntheticTerrain(size, seed, { maxHeight, featureCells: size / 3 });
  const heights = new Float32Array(width * height);
  for (let r = 0; r < height; r++) heights.set(square.subarray(r * size, r * size + width), r * width);
  return { width, height, heights };
}

/** The same DEM with discs of nodata (value `noData`) punched into it, some across tile borders. */
export function withHoles(dem, holes, noData = -9999) {
  const heights = Float32Array.from(dem.heights);
  for (const [cx, cy, radius] of holes)
    for (let r = Math.max(0, cy - radius); r <= Math.min(dem.height - 1, cy + radius); r++)
      for (let c = Math.max(0, cx - radius); c <= Math.min(dem.width - 1, cx + radius); c++)
        if ((c - cx) ** 2 + (r - cy) ** 2 <= radius * radius) heights[r * dem.width + c] = noData;
  return { ...dem, heights, noData };
}

/** A single-band float32 GeoTIFF of the DEM, EPSG:4326, north-west sample centre at (lon, lat). */
export function geotiffBytes(dem, { lon = 138.5, lat = 35.5, step = 1 / 3600, noData } = {}) {
  const metadata = {
    width: dem.width,
    height: dem.height,
    BitsPerSample: [32],
    SampleFormat: [3],
    ModelPixelScale: [step, step, 0],
    // the corner of the north-west pixel (PixelIsArea): half a step west and north of its centre
    ModelTiepoint: [0, 0, 0, lon - step / 2, lat + step / 2, 0],
    GeographicTypeGeoKey: 4326,
    GTModelTypeGeoKey: 2,
    GTRasterTypeGeoKey: 1,
  };
  if (noData !== undefined) metadata.GDAL_NODATA = `${noData}\0`;
  return writeArrayBuffer(Float32Array.from(dem.heights), metadata);
}
