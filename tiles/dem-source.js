// DEM sources: a height grid read window by window (docs/tiles.md "Input"). One interface whatever
// the input: { width, height, cellSize: [dx, dy], noData, georeference, dataType, read(window),
// isValid(value), forWorkers(), close() }.
//
// Inputs: a { width, height, heights, cellSize?, noData?, georeference? } object; or a GeoTIFF or
// PNG given as an ArrayBuffer, a typed array, a Blob, or (Node only) a file path. GeoTIFFs are read
// through the `geotiff` package, window by window (tiled GeoTIFFs, such as COGs, read only the blocks
// a window touches; a stripped one decodes whole strips). PNGs are decoded whole with `fast-png`:
// 16-bit grey as heights, 8-bit RGB(A) as Mapbox terrain-RGB (the decoder of lib/terrain.js).
//
// forWorkers() describes the source for openDescribed() in a worker: heights go in a
// SharedArrayBuffer where there is one (every worker reads the same memory), files by path, Blobs as
// Blobs (structured clone shares them).
//
// A damaged file is refused when it is opened, before any tile is built (tiles/dem-check.js), and a
// read that fails or finds the file shorter than at the start rejects the build.

// The decoders are loaded when a file needs them: a DEM given as an array (and every user of the
// library who never builds tiles from a file) does without them.
const geotiff = () => import('geotiff');
const fastPng = () => import('fast-png');
import { checkGeoTiff, checkPngEnd } from './dem-check.js';
import { describe } from '../wasm/describe.js';

const isNode = typeof process !== 'undefined' && !!process.versions?.node;
const hasShared = typeof SharedArrayBuffer === 'function' && (isNode || globalThis.crossOriginIsolated === true);

function cellSizePair(cellSize, where) {
  if (cellSize === undefined) return [1, 1];
  const pair = typeof cellSize === 'number' ? [cellSize, cellSize] : Array.from(cellSize ?? []);
  if (pair.length !== 2 || !pair.every((v) => typeof v === 'number' && Number.isFinite(v) && v > 0))
    throw new TypeError(`${where}: 'cellSize' must be a positive number or [dx, dy], got ${describe(cellSize)}`);
  return pair;
}

const isTiff = (b) =>
  (b[0] === 0x49 && b[1] === 0x49 && (b[2] === 42 || b[2] === 43) && b[3] === 0) ||
  (b[0] === 0x4d && b[1] === 0x4d && b[2] === 0 && (b[3] === 42 || b[3] === 43));
const isPng = (b) => b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47;

/** A source over heights in memory (row-major, row 0 north). */
class ArraySource {
  constructor({ width, height, heights, cellSize, noData, georeference = null, dataType }) {
    this.width = width;
    this.height = height;
    this.heights = heights;
    this.cellSize = cellSize;
    this.noData = noData ?? null;
    this.georeference = georeference;
    this.dataType = dataType ?? heights.constructor.name;
  }

  isValid(v) {
    return v === v && v !== this.noData; // NaN is never data
  }

  /** Heights of the window { col0, col1, row0, row1 } (inclusive), row-major, as a Float64Array. */
  async read({ col0, col1, row0, row1 }) {
    const w = col1 - col0 + 1;
    const out = new Float64Array(w * (row1 - row0 + 1));
    for (let r = row0, k = 0; r <= row1; r++, k += w) {
      const start = r * this.width + col0;
      out.set(this.heights.subarray(start, start + w), k);
    }
    return out;
  }

  forWorkers() {
    let heights = this.heights;
    if (hasShared && !(heights.buffer instanceof SharedArrayBuffer)) {
      const shared = new heights.constructor(new SharedArrayBuffer(heights.byteLength));
      shared.set(heights);
      this.heights = heights = shared; // later reads here use the shared copy too
    }
    return {
      kind: 'array',
      width: this.width,
      height: this.height,
      heights,
      cellSize: this.cellSize,
      noData: this.noData,
      georeference: this.georeference,
      dataType: this.dataType,
    };
  }

  close() {}
}

// The sample positions of a GeoTIFF: sample (col, row) sits at origin + (col, row) * resolution, at
// the pixel's centre for PixelIsArea rasters (the default) and at its corner for PixelIsPoint.
function geotiffGeoreference(image) {
  let keys;
  try {
    keys = image.getGeoKeys() ?? {};
  } catch {
    return null;
  }
  let origin, resolution;
  try {
    origin = image.getOrigin();
    resolution = image.getResolution();
  } catch {
    return null;
  }
  const epsg = keys.ProjectedCSTypeGeoKey ?? keys.GeographicTypeGeoKey ?? null;
  const half = keys.GTRasterTypeGeoKey === 2 ? 0 : 0.5;
  return {
    epsg: epsg && epsg !== 32767 ? epsg : null,
    geographic: keys.GTModelTypeGeoKey === 2 || (!keys.ProjectedCSTypeGeoKey && !!keys.GeographicTypeGeoKey),
    origin: [origin[0] + half * resolution[0], origin[1] + half * resolution[1]],
    resolution: [resolution[0], resolution[1]],
  };
}

// Metres per sample of a georeferenced grid: the resolution for projected CRSs, and for geographic
// ones degrees turned into metres on a sphere of the WGS84 semi-major axis at the grid's mid latitude.
function metresPerSample(georeference, height) {
  const [rx, ry] = georeference.resolution;
  if (!georeference.geographic) return [Math.abs(rx), Math.abs(ry)];
  const lat = ((georeference.origin[1] + (ry * (height - 1)) / 2) * Math.PI) / 180;
  const m = (6378137 * Math.PI) / 180;
  return [Math.abs(rx) * m * Math.cos(lat), Math.abs(ry) * m];
}

class GeoTiffSource {
  constructor(tiff, image, origin, { noData }, { name, requiredBytes, fileAccess }) {
    this.tiff = tiff;
    this.image = image;
    this.origin = origin; // how to reopen it in a worker: { path } | { blob } | { buffer }
    this.name = name;
    this.requiredBytes = requiredBytes; // the end of the raster's last block
    this.fileAccess = fileAccess; // how a path's size is read again (Node)
    this.width = image.getWidth();
    this.height = image.getHeight();
    const bands = image.getSamplesPerPixel();
    if (bands !== 1) throw new Error(`buildTiles: the GeoTIFF has ${bands} bands; a DEM must have one`);
    const gdal = image.getGDALNoData();
    this.noData = noData ?? (gdal === null || gdal === undefined ? null : gdal);
    this.georeference = geotiffGeoreference(image);
    this.cellSize =
      this.georeference && this.georeference.resolution[0] ? metresPerSample(this.georeference, this.height) : [1, 1];
    this.dataType = `${['', 'uint', 'int', 'float'][image.getSampleFormat?.() ?? 1] ?? 'uint'}${image.getBitsPerSample()}`;
  }

  isValid(v) {
    return v === v && v !== this.noData;
  }

  async read({ col0, col1, row0, row1 }) {
    const where = `buildTiles: ${this.name}: rows ${row0}..${row1}, columns ${col0}..${col1}`;
    let raster;
    try {
      raster = await this.image.readRasters({
        window: [col0, row0, col1 + 1, row1 + 1],
        samples: [0],
        interleave: true,
      });
    } catch (error) {
      throw new Error(`${where} could not be read: ${error?.message ?? error}`);
    }
    const expected = (col1 - col0 + 1) * (row1 - row0 + 1);
    if (raster.length !== expected)
      throw new Error(`${where} came back with ${raster.length} samples instead of ${expected}`);
    // A file read by path can shrink under a run, and its reads then return zeros past the new end;
    // a Blob or bytes in memory cannot.
    if (this.origin.path) {
      const size = await this.fileAccess.size(this.origin.path);
      if (size < this.requiredBytes)
        throw new Error(
          `buildTiles: ${this.name} was cut short while it was read: it has ${size.toLocaleString('en-US')} bytes now, its raster needs ${this.requiredBytes.toLocaleString('en-US')}`,
        );
    }
    return raster instanceof Float64Array ? raster : Float64Array.from(raster);
  }

  forWorkers() {
    return { kind: 'geotiff', ...this.origin, noData: this.noData, name: this.name, requiredBytes: this.requiredBytes };
  }

  close() {
    this.tiff?.close?.();
  }
}

async function pngHeights(bytes, where, name) {
  checkPngEnd(bytes, `${where}: ${name}`);
  let png;
  try {
    png = (await fastPng()).decode(bytes);
  } catch (error) {
    throw new Error(`${where}: ${name} is not a readable PNG: ${error?.message ?? error}`);
  }
  const { width, height, data, channels, depth } = png;
  const count = width * height;
  let heights;
  if (channels === 1 || (channels === 2 && depth === 16)) {
    heights = new Float32Array(count);
    for (let i = 0; i < count; i++) heights[i] = data[i * channels];
  } else if ((channels === 3 || channels === 4) && depth === 8) {
    // Mapbox terrain-RGB, as lib/terrain.js decodes it: h = -10000 + (R * 65536 + G * 256 + B) * 0.1.
    heights = new Float32Array(count);
    for (let i = 0; i < count; i++) {
      const k = i * channels;
      heights[i] = -10000 + (data[k] * 65536 + data[k + 1] * 256 + data[k + 2]) * 0.1;
    }
  } else {
    throw new Error(
      `${where}: unsupported PNG (${channels} channels of ${depth} bits): use 16-bit grey heights or 8-bit terrain-RGB`,
    );
  }
  return { width, height, heights, dataType: channels === 1 || channels === 2 ? `uint${depth}` : 'terrain-rgb' };
}

/**
 * Opens a GeoTIFF with open(geotiffModule) and checks that it is whole (tiles/dem-check.js) before
 * the source exists. name: how errors name the file; fileSize: its length in bytes.
 */
async function openGeoTiff(open, origin, options, { where, name, fileSize, fileAccess = null }) {
  let tiff, image;
  try {
    tiff = await open(await geotiff());
    image = await tiff.getImage();
  } catch (error) {
    tiff?.close?.();
    throw new Error(
      `${where}: ${name} could not be opened as a GeoTIFF (its header or image directory is damaged or cut short): ${error?.message ?? error}`,
    );
  }
  try {
    const requiredBytes = await checkGeoTiff(image, { name: `${where}: ${name}`, fileSize });
    return new GeoTiffSource(tiff, image, origin, options, { name, requiredBytes, fileAccess });
  } catch (error) {
    tiff.close?.();
    throw error;
  }
}

// name: how errors call the file (a path or a File's name); bytes without one are "the PNG" or "the GeoTIFF".
async function fromBytes(bytes, options, where, name) {
  if (isPng(bytes))
    return new ArraySource({
      ...(await pngHeights(bytes, where, name ?? 'the PNG')),
      cellSize: options.cellSize,
      noData: options.noData,
    });
  if (!isTiff(bytes))
    throw new Error(
      `${where}: the DEM is neither a GeoTIFF nor a PNG (it starts with bytes ${Array.from(bytes.subarray(0, 4)).join(' ')})`,
    );
  const buffer =
    bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? bytes.buffer : bytes.slice().buffer;
  return openGeoTiff((g) => g.fromArrayBuffer(buffer), { buffer }, options, {
    where,
    name: name ?? 'the GeoTIFF',
    fileSize: buffer.byteLength,
  });
}

/**
 * Opens a DEM. options: { noData, cellSize } override what the file says (cellSize: for the local
 * frame of a DEM without georeference). fileAccess: how this platform reads files by path
 * (tiles/node-files.js in Node; null in browsers, which have no paths).
 */
export async function openDem(dem, options = {}, fileAccess = null) {
  const where = 'buildTiles';
  if (dem === null || dem === undefined) throw new TypeError(`${where}: no DEM given`);
  let source;
  if (typeof dem === 'string') {
    if (!fileAccess)
      throw new TypeError(`${where}: a file path needs Node; in a browser pass an ArrayBuffer or a Blob`);
    const head = await fileAccess.head(dem, 8);
    if (isPng(head)) {
      source = await fromBytes(await fileAccess.bytes(dem), options, where, dem);
    } else if (isTiff(head)) {
      source = await openGeoTiff((g) => g.fromFile(dem), { path: dem }, options, {
        where,
        name: dem,
        fileSize: await fileAccess.size(dem),
        fileAccess,
      });
    } else {
      throw new Error(`${where}: ${dem} is neither a GeoTIFF nor a PNG`);
    }
  } else if (typeof Blob !== 'undefined' && dem instanceof Blob) {
    const head = new Uint8Array(await dem.slice(0, 8).arrayBuffer());
    const name = dem.name ? String(dem.name) : undefined;
    // geotiff reads Blobs window by window through FileReader, which Node does not have: there the
    // Blob is read whole.
    if (isPng(head) || (isTiff(head) && typeof FileReader === 'undefined'))
      source = await fromBytes(new Uint8Array(await dem.arrayBuffer()), options, where, name);
    else if (isTiff(head))
      source = await openGeoTiff((g) => g.fromBlob(dem), { blob: dem }, options, {
        where,
        name: name ?? 'the GeoTIFF Blob',
        fileSize: dem.size,
      });
    else throw new Error(`${where}: ${name ?? 'the Blob'} is neither a GeoTIFF nor a PNG`);
  } else if (
    dem instanceof ArrayBuffer ||
    (typeof SharedArrayBuffer === 'function' && dem instanceof SharedArrayBuffer)
  ) {
    source = await fromBytes(new Uint8Array(dem), options, where);
  } else if (dem instanceof Uint8Array) {
    source = await fromBytes(dem, options, where);
  } else if (typeof dem === 'object' && 'heights' in dem) {
    const { width, height, heights } = dem;
    if (!Number.isInteger(width) || !Number.isInteger(height) || width < 2 || height < 2)
      throw new RangeError(
        `${where}: DEM 'width' and 'height' must be integers >= 2, got ${describe(width)} x ${describe(height)}`,
      );
    if (!ArrayBuffer.isView(heights) || heights instanceof DataView || typeof heights[0] === 'bigint')
      throw new TypeError(`${where}: DEM 'heights' must be a typed array of numbers, got ${describe(heights)}`);
    if (heights.length !== width * height)
      throw new RangeError(
        `${where}: DEM 'heights' has ${heights.length} values, expected width * height = ${width * height}`,
      );
    const noData = options.noData ?? dem.noData;
    if (noData !== undefined && noData !== null && typeof noData !== 'number')
      throw new TypeError(`${where}: DEM 'noData' must be a number, got ${describe(noData)}`);
    source = new ArraySource({
      width,
      height,
      heights,
      cellSize: cellSizePair(options.cellSize ?? dem.cellSize, where),
      noData,
      georeference: dem.georeference ?? null,
    });
  } else {
    throw new TypeError(
      `${where}: the DEM must be { width, height, heights }, a GeoTIFF or PNG (ArrayBuffer, Blob or file path), got ${describe(dem)}`,
    );
  }
  if (options.cellSize !== undefined) source.cellSize = cellSizePair(options.cellSize, where);
  return source;
}

/** The source forWorkers() described, opened in a worker (fileAccess: as for openDem). */
export async function openDescribed(d, fileAccess = null) {
  if (d.kind === 'array') return new ArraySource(d);
  const { fromFile, fromBlob, fromArrayBuffer } = await geotiff();
  let tiff;
  if (d.path) tiff = await fromFile(d.path);
  else if (d.blob) tiff = await fromBlob(d.blob);
  else tiff = await fromArrayBuffer(d.buffer);
  // Checked whole when the build opened it; reads here still compare the file's size with d.requiredBytes.
  const origin = d.path ? { path: d.path } : d.blob ? { blob: d.blob } : { buffer: d.buffer };
  return new GeoTiffSource(
    tiff,
    await tiff.getImage(),
    origin,
    { noData: d.noData },
    { name: d.name, requiredBytes: d.requiredBytes, fileAccess },
  );
}
