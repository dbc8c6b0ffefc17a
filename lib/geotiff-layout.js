// GeoTIFFs of a chosen layout, for tests and benchmarks: the `geotiff` package's writer makes one
// strip of the whole image, while real DEMs come in many strips or in tiles (COGs). ifdBytes()
// encodes a TIFF image directory; stripsOrTilesGeoTiff() writes a whole float32 GeoTIFF in memory
// (header, directory, then the blocks, so that a file cut short loses blocks, not its directory).

export const SHORT = 3,
  LONG = 4,
  DOUBLE = 12,
  ASCII = 2;
const TYPE_BYTES = { [SHORT]: 2, [LONG]: 4, [DOUBLE]: 8, [ASCII]: 1 };

/** The GeoTIFF tags of an EPSG:4326 grid: `step` degrees a sample, north-west sample centre at lon, lat. */
export function geodeticTags({ lon, lat, step, noData }) {
  const tags = [
    [33550, DOUBLE, [step, step, 0]],
    [33922, DOUBLE, [0, 0, 0, lon - step / 2, lat + step / 2, 0]], // the corner of the north-west pixel
    [34735, SHORT, [1, 1, 0, 3, 1024, 0, 1, 2, 1025, 0, 1, 1, 2048, 0, 1, 4326]],
  ];
  if (noData !== undefined) tags.push([42113, ASCII, Array.from(`${noData}\0`, (ch) => ch.charCodeAt(0))]);
  return tags;
}

/**
 * A little-endian TIFF image directory at byte `at` of its file: entries [tag, type, values] (in
 * tag order), then the values that do not fit in an entry's 4 bytes.
 */
export function ifdBytes(entries, at) {
  const head = 2 + 12 * entries.length + 4;
  const extras = [];
  let extraBytes = 0;
  const ifd = Buffer.alloc(head);
  ifd.writeUInt16LE(entries.length, 0);
  entries.forEach(([tag, type, values], i) => {
    const p = 2 + 12 * i;
    ifd.writeUInt16LE(tag, p);
    ifd.writeUInt16LE(type, p + 2);
    ifd.writeUInt32LE(values.length, p + 4);
    const bytes = Buffer.alloc(Math.max(4, values.length * TYPE_BYTES[type]));
    values.forEach((v, k) => {
      if (type === SHORT) bytes.writeUInt16LE(v, 2 * k);
      else if (type === LONG) bytes.writeUInt32LE(v, 4 * k);
      else if (type === DOUBLE) bytes.writeDoubleLE(v, 8 * k);
      else bytes.writeUInt8(v, k);
    });
    if (values.length * TYPE_BYTES[type] <= 4) bytes.copy(ifd, p + 8, 0, 4);
    else {
      ifd.writeUInt32LE(at + head + extraBytes, p + 8);
      const padded = bytes.length % 2 ? Buffer.concat([bytes, Buffer.alloc(1)]) : bytes; // word-aligned
      extras.push(padded);
      extraBytes += padded.length;
    }
  });
  return Buffer.concat([ifd, ...extras]);
}

/** The 8-byte little-endian TIFF header pointing at the first directory. */
export function tiffHeader(ifdOffset) {
  const header = Buffer.alloc(8);
  header.write('II', 0, 'latin1');
  header.writeUInt16LE(42, 2);
  header.writeUInt32LE(ifdOffset, 4);
  return header;
}

/**
 * A float32 GeoTIFF of dem = { width, height, heights } in memory, uncompressed, as
 * `layout: 'strips'` (rowsPerStrip rows each) or `'tiles'` (block x block samples). compression
 * and sampleFormat only set their tags (to test how readers refuse what they cannot decode). Returns a
 * Uint8Array.
 */
export function layoutGeoTiff(
  dem,
  {
    layout = 'strips',
    rowsPerStrip = 16,
    block = 64,
    compression = 1,
    sampleFormat = 3,
    lon = 138.5,
    lat = 35.5,
    step = 1 / 3600,
    noData,
  } = {},
) {
  const { width, height, heights } = dem;
  const blocks = [];
  if (layout === 'tiles') {
    for (let by = 0; by < Math.ceil(height / block); by++)
      for (let bx = 0; bx < Math.ceil(width / block); bx++) {
        const t = new Float32Array(block * block);
        for (let r = 0; r < block && by * block + r < height; r++)
          for (let c = 0; c < block && bx * block + c < width; c++)
            t[r * block + c] = heights[(by * block + r) * width + bx * block + c];
        blocks.push(Buffer.from(t.buffer));
      }
  } else {
    for (let row = 0; row < height; row += rowsPerStrip)
      blocks.push(
        Buffer.from(
          Float32Array.from(heights.subarray(row * width, Math.min(height, row + rowsPerStrip) * width)).buffer,
        ),
      );
  }
  const layoutTags = (offsets) =>
    layout === 'tiles'
      ? [
          [322, LONG, [block]],
          [323, LONG, [block]],
          [324, LONG, offsets],
          [325, LONG, blocks.map((b) => b.length)],
        ]
      : [
          [273, LONG, offsets],
          [278, LONG, [rowsPerStrip]],
          [279, LONG, blocks.map((b) => b.length)],
        ];
  const entries = (offsets) =>
    [
      [256, LONG, [width]],
      [257, LONG, [height]],
      [258, SHORT, [32]],
      [259, SHORT, [compression]],
      [262, SHORT, [1]],
      [277, SHORT, [1]],
      [284, SHORT, [1]],
      ...layoutTags(offsets),
      [339, SHORT, [sampleFormat]],
      ...geodeticTags({ lon, lat, step, noData }),
    ].sort((a, b) => a[0] - b[0]);
  // The directory's length does not depend on the offsets' values: measure it, then place the blocks.
  const directoryLength = ifdBytes(entries(blocks.map(() => 0)), 8).length;
  const offsets = [];
  let at = 8 + directoryLength;
  for (const b of blocks) (offsets.push(at), (at += b.length));
  return new Uint8Array(Buffer.concat([tiffHeader(8), ifdBytes(entries(offsets), 8), ...blocks]));
}
