// Damaged DEMs are refused, never tiled (docs/tiles.md "Damaged files"): GeoTIFFs cut short in
// strips and in tiles, byte counts past the end, a compression or sample format it cannot read, a
// strip that does not decode, a file that shrinks during the run, a truncated PNG. Each is refused
// with an Error naming the file and what is wrong, from a path, from bytes and from a Blob, and
// no tileset.json is written; a run stopped by a file cut short resumes, once the file is whole
// again, to the files of one run. Intact files of every layout still tile the same.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync, existsSync, truncateSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { encode } from 'fast-png';
import { init, writeTileset, tileState } from '../../wasm/node.js';
import { layoutGeoTiff } from '../../lib/geotiff-layout.js';
import { files } from './dir-files.js';
import { terrain, geotiffBytes } from './tile-dems.js';

const bin = new URL('../../bin/restricted-lod.js', import.meta.url).pathname;
const work = mkdtempSync(join(tmpdir(), 'rlod-damaged-'));
afterAll(() => rmSync(work, { recursive: true, force: true }));

const dem = terrain(257, 193, 4, 300);
const OPTIONS = { tileSize: 64, maxError: 2, workers: 2 };
const LAYOUTS = {
  'one strip (the geotiff writer)': new Uint8Array(geotiffBytes(dem)),
  'strips of 16 rows': layoutGeoTiff(dem, { layout: 'strips', rowsPerStrip: 16 }),
  'tiles of 64 x 64': layoutGeoTiff(dem, { layout: 'tiles', block: 64 }),
};

let lod;
beforeAll(async () => {
  lod = await init();
});

/** Writes buildTiles(input) into a new folder; resolves with { error, out }. */
async function tileInto(input, name, options = {}) {
  const out = join(work, name);
  try {
    await writeTileset(lod.buildTiles(input, { ...OPTIONS, ...options }), out);
    return { out, error: null };
  } catch (error) {
    return { out, error };
  }
}

function written(out) {
  return existsSync(out) ? Object.keys(files(out)) : [];
}

let reference; // the files of the intact DEM, from its one-strip GeoTIFF
test('intact GeoTIFFs of every layout tile to the same files', async () => {
  for (const [layout, bytes] of Object.entries(LAYOUTS)) {
    const { out, error } = await tileInto(bytes, `whole-${Object.keys(LAYOUTS).indexOf(layout)}`);
    expect(error).toBeNull();
    const got = files(out);
    expect(Object.keys(got)).toContain('tileset.json');
    reference ??= got;
    expect(got).toEqual(reference);
  }
}, 120_000);

describe.each(Object.entries(LAYOUTS))('a GeoTIFF in %s, cut short', (layout, bytes) => {
  // Cuts inside the image directory, in the first blocks, in the middle, and one byte short.
  const cuts = [
    ['in its directory', 60],
    ['at 2%', 0.02 * bytes.length],
    ['at 30%', 0.3 * bytes.length],
    ['at 60%', 0.6 * bytes.length],
    ['one byte short', bytes.length - 1],
  ];
  test.each(cuts)(
    '%s: refused from a path, bytes and a Blob before any tile',
    async (label, length) => {
      const cut = bytes.slice(0, Math.floor(length));
      const fraction = cut.length;
      const path = join(work, `cut-${layout.length}-${fraction}.tif`);
      writeFileSync(path, cut);
      const inputs = [
        [path, path],
        [cut.buffer, 'the GeoTIFF'],
        [cut, 'the GeoTIFF'],
        [new Blob([cut]), 'the GeoTIFF'],
      ];
      for (const [input, name] of inputs) {
        const { out, error } = await tileInto(input, `cut-${fraction}-${inputs.findIndex((i) => i[0] === input)}`);
        expect(error).toBeInstanceOf(Error);
        const tiff =
          /^buildTiles: (.+) is truncated: (strip|tile) ([\d,]+) of ([\d,]+) ends at byte ([\d,]+) but the file has ([\d,]+) bytes$/.exec(
            error.message,
          );
        const directory =
          /^buildTiles: (.+) could not be opened as a GeoTIFF \(its header or image directory is damaged or cut short\)/.exec(
            error.message,
          );
        expect(tiff ?? directory).not.toBeNull();
        expect(!!directory).toBe(label === 'in its directory');
        expect((tiff ?? directory)[1]).toBe(name);
        if (tiff) {
          expect(tiff[2]).toBe(layout.startsWith('tiles') ? 'tile' : 'strip');
          expect(Number(tiff[6].replace(/,/g, ''))).toBe(cut.length);
          expect(Number(tiff[5].replace(/,/g, ''))).toBeGreaterThan(cut.length);
        }
        expect(written(out)).toEqual([]); // refused when opened: not a tile, not a state file
      }
    },
    60_000,
  );
});

/** A copy of bytes with the value of `tag` (a SHORT or LONG stored in its entry) set to value. */
function withTag(bytes, tag, value, index = 0) {
  const copy = bytes.slice();
  const view = new DataView(copy.buffer);
  const ifd = view.getUint32(4, true);
  for (let i = 0, n = view.getUint16(ifd, true); i < n; i++) {
    const at = ifd + 2 + 12 * i;
    if (view.getUint16(at, true) !== tag) continue;
    const type = view.getUint16(at + 2, true),
      size = type === 3 ? 2 : 4;
    const where = view.getUint32(at + 4, true) * size <= 4 ? at + 8 : view.getUint32(at + 8, true);
    if (type === 3) view.setUint16(where + 2 * index, value, true);
    else view.setUint32(where + 4 * index, value, true);
    return copy;
  }
  throw new Error(`no tag ${tag}`);
}

test('byte counts that point past the end of a whole file are refused, naming the block', async () => {
  const bytes = LAYOUTS['strips of 16 rows'];
  const damaged = withTag(bytes, 279, 10_000_000, 5); // strip 5's byte count
  const { out, error } = await tileInto(damaged, 'past-end');
  expect(error.message).toMatch(
    new RegExp(
      `^buildTiles: the GeoTIFF is truncated: strip 5 of 13 ends at byte [\\d,]+ but the file has ${bytes.length.toLocaleString('en-US')} bytes$`,
    ),
  );
  expect(written(out)).toEqual([]);
});

test('a compression or a sample format it cannot read is refused by name', async () => {
  const bytes = LAYOUTS['tiles of 64 x 64'];
  const jpeg2000 = await tileInto(withTag(bytes, 259, 34712), 'jpeg2000');
  expect(jpeg2000.error.message).toBe(
    'buildTiles: the GeoTIFF uses JPEG 2000 compression; it reads GeoTIFFs compressed with none, LZW, Deflate, PackBits, LERC, Zstandard',
  );
  const unknown = await tileInto(withTag(bytes, 259, 9), 'compression-9');
  expect(unknown.error.message).toMatch(/^buildTiles: the GeoTIFF uses compression 9, which is not a TIFF compression/);
  const complex = await tileInto(withTag(bytes, 339, 6), 'complex'); // SampleFormat 6: complex floats
  expect(complex.error.message).toBe(
    'buildTiles: the GeoTIFF holds 32-bit samples of sample format 6; a DEM must be 8-, 16- or 32-bit integers or 16-, 32- or 64-bit floats',
  );
  for (const r of [jpeg2000, unknown, complex]) expect(written(r.out)).toEqual([]);
});

test('a strip that does not decode rejects the build, and no tileset.json is written', async () => {
  // Deflate named, raw floats stored: every strip fails to inflate when a worker reads it.
  const damaged = withTag(LAYOUTS['strips of 16 rows'], 259, 8);
  const { out, error } = await tileInto(damaged, 'undecodable');
  expect(error.message).toMatch(/^buildTiles: the GeoTIFF: rows \d+\.\.\d+, columns \d+\.\.\d+ could not be read: /);
  expect(written(out)).not.toContain('tileset.json');
});

test('a file cut short during the run rejects it; made whole again, the run resumes to the files of one run', async () => {
  const bytes = LAYOUTS['tiles of 64 x 64'];
  const path = join(work, 'shrinks.tif');
  writeFileSync(path, bytes);
  const out = join(work, 'shrinks');
  let done = 0;
  const onProgress = () => {
    if (++done === 4) truncateSync(path, Math.floor(bytes.length / 2));
  };
  await expect(
    writeTileset(lod.buildTiles(path, { ...OPTIONS, onProgress, resume: tileState(out) }), out),
  ).rejects.toThrow(
    new RegExp(
      `^buildTiles: ${path} was cut short while it was read: it has [\\d,]+ bytes now, its raster needs [\\d,]+$`,
    ),
  );
  expect(written(out)).not.toContain('tileset.json');
  expect(written(out).length).toBeGreaterThan(0); // the tiles done before the cut stay, for a resume
  writeFileSync(path, bytes);
  const summary = await writeTileset(lod.buildTiles(path, { ...OPTIONS, resume: tileState(out) }), out);
  expect(summary.complete).toBe(true);
  expect(files(out)).toEqual(reference);
}, 120_000);

test('the CLI stops with the Error and exit code 1 on a truncated GeoTIFF', () => {
  const path = join(work, 'cli-cut.tif');
  const bytes = LAYOUTS['strips of 16 rows'];
  writeFileSync(path, bytes.subarray(0, Math.floor(bytes.length * 0.6)));
  const out = join(work, 'cli-out');
  const r = spawnSync(process.execPath, [bin, 'tiles', path, out, '--tile-size', '64', '--workers', '2'], {
    encoding: 'utf8',
  });
  expect(r.status).toBe(1);
  expect(r.stderr).toMatch(
    new RegExp(`restricted-lod tiles: buildTiles: ${path} is truncated: strip \\d+ of 13 ends at byte`),
  );
  expect(r.stdout).not.toMatch(/tileset\.json written/);
  expect(written(out)).toEqual([]);
});

test('a truncated PNG is refused from a path and from bytes; a whole one tiles', async () => {
  const heights = Uint16Array.from(dem.heights, (h) => Math.round(h * 10));
  const png = encode({ width: dem.width, height: dem.height, data: heights, depth: 16, channels: 1 });
  const path = join(work, 'cut.png');
  for (const fraction of [0.3, 0.9, 1 - 1 / png.length]) {
    const cut = png.slice(0, Math.floor(png.length * fraction));
    writeFileSync(path, cut);
    for (const [input, name] of [
      [path, path],
      [cut, 'the PNG'],
    ]) {
      const { out, error } = await tileInto(input, `png-${fraction}`);
      expect(error.message).toBe(
        `buildTiles: ${name} is truncated: a PNG ends with an IEND chunk, and this one stops after ${cut.length.toLocaleString('en-US')} bytes without it`,
      );
      expect(written(out)).toEqual([]);
    }
  }
  const whole = await tileInto(png, 'png-whole');
  expect(whole.error).toBeNull();
  expect(written(whole.out)).toContain('tileset.json');
}, 60_000);
