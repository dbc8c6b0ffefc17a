// Is a DEM file whole and readable? Decided before any tile is built (docs/tiles.md "Damaged
// files"): a cut download, a partial copy or a corrupt strip is refused with an Error naming the
// file and what is wrong. A windowed reader never notices by itself: bytes past the end of a file
// come back as zeros, and a tileset built from them looks complete.

const count = (n) => n.toLocaleString('en-US');

// The compressions that the `geotiff` package decodes in Node and in browsers alike. Others it
// names (JPEG, WebP) are lossy image codecs, or need a browser's image decoder, or it has no decoder
// for at all.
const DECODABLE = new Map([
  [1, 'none'],
  [5, 'LZW'],
  [8, 'Deflate'],
  [32946, 'Deflate'],
  [32773, 'PackBits'],
  [34887, 'LERC'],
  [50000, 'Zstandard'],
]);
const UNDECODABLE_NAMES = new Map([
  [2, 'CCITT RLE'],
  [3, 'CCITT fax 3'],
  [4, 'CCITT fax 4'],
  [6, 'old-style JPEG'],
  [7, 'JPEG'],
  [34712, 'JPEG 2000'],
  [50001, 'WebP'],
]);

// Sample formats (TIFF SampleFormat) and the bit depths read of each.
const SAMPLE_BITS = new Map([
  [1, { kind: 'unsigned integer', bits: [8, 16, 32] }],
  [2, { kind: 'signed integer', bits: [8, 16, 32] }],
  [3, { kind: 'floating point', bits: [16, 32, 64] }],
]);

const first = (value) => (value && typeof value === 'object' && 'length' in value ? value[0] : value);

/**
 * Checks a GeoTIFF image (a `geotiff` GeoTIFFImage) against the size of its file: its compression
 * and sample format are ones it can read, it names one byte range per strip or tile, and each lies
 * inside the file. Throws an Error naming `name` and the first thing wrong; otherwise returns the
 * number of bytes the raster needs (the end of its last block), which later reads compare with the
 * file's size again, in case the file shrinks during the run.
 */
export async function checkGeoTiff(image, { name, fileSize }) {
  const directory = image.fileDirectory;
  const compression = first(directory.getValue('Compression')) ?? 1;
  if (!DECODABLE.has(compression)) {
    const known = UNDECODABLE_NAMES.get(compression);
    const readable = [...new Set(DECODABLE.values())].join(', ');
    throw new Error(
      `${name} uses ${known ? `${known} compression` : `compression ${compression}, which is not a TIFF compression restricted-lod knows`}; it reads GeoTIFFs compressed with ${readable}`,
    );
  }
  const format = first(directory.getValue('SampleFormat')) ?? 1;
  const bits = first(directory.getValue('BitsPerSample'));
  const sample = SAMPLE_BITS.get(format);
  if (!sample || !sample.bits.includes(bits))
    throw new Error(
      `${name} holds ${bits}-bit samples of ${sample ? sample.kind : `sample format ${format}`}; a DEM must be 8-, 16- or 32-bit integers or 16-, 32- or 64-bit floats`,
    );

  const tiled = !directory.hasTag('StripOffsets');
  const block = tiled ? 'tile' : 'strip';
  if (!directory.hasTag(tiled ? 'TileOffsets' : 'StripOffsets'))
    throw new Error(`${name} is damaged: its image directory names neither strips nor tiles`);
  const offsets = await directory.loadValue(tiled ? 'TileOffsets' : 'StripOffsets');
  const byteCounts = directory.hasTag(tiled ? 'TileByteCounts' : 'StripByteCounts')
    ? await directory.loadValue(tiled ? 'TileByteCounts' : 'StripByteCounts')
    : [];
  const width = image.getWidth(),
    height = image.getHeight();
  const needed = tiled
    ? Math.ceil(width / image.getTileWidth()) * Math.ceil(height / image.getTileHeight())
    : Math.ceil(height / image.getTileHeight());
  if (offsets.length < needed || byteCounts.length < needed)
    throw new Error(
      `${name} is damaged: a ${count(width)} x ${count(height)} raster needs ${count(needed)} ${block}s, but its image directory gives ${count(Math.min(offsets.length, byteCounts.length))} ${block} byte ranges`,
    );

  let end = 0;
  for (let i = 0; i < needed; i++) {
    const offset = Number(offsets[i]),
      length = Number(byteCounts[i]);
    if (length === 0) continue; // a sparse block: the reader fills it with nodata
    if (offset + length > fileSize)
      throw new Error(
        `${name} is truncated: ${block} ${count(i)} of ${count(needed)} ends at byte ${count(offset + length)} but the file has ${count(fileSize)} bytes`,
      );
    end = Math.max(end, offset + length);
  }
  return end;
}

const PNG_END = [0, 0, 0, 0, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82]; // an empty IEND chunk

/** Throws unless the PNG's bytes end with its IEND chunk, as every whole PNG does. */
export function checkPngEnd(bytes, name) {
  const tail = bytes.subarray(bytes.length - PNG_END.length);
  if (bytes.length < PNG_END.length + 8 || PNG_END.some((b, i) => tail[i] !== b))
    throw new Error(
      `${name} is truncated: a PNG ends with an IEND chunk, and this one stops after ${count(bytes.length)} bytes without it`,
    );
}
