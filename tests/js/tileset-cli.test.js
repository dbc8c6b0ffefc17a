// The CLI (bin/restricted-lod.js) on a GeoTIFF: the GLBs pass the Khronos glTF validator with no
// error, tileset.json is a 3D Tiles 1.1 quadtree with monotone errors; a run killed halfway and
// started again, and a run split into shards and levels, end with the same files as one run.
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, writeFileSync, existsSync, rmSync } from 'node:fs';
import { files } from './dir-files.js';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import validator from 'gltf-validator';
import { terrain, withHoles, geotiffBytes } from './tile-dems.js';

const bin = new URL('../../bin/restricted-lod.js', import.meta.url).pathname;
const work = mkdtempSync(join(tmpdir(), 'rlod-cli-'));
const dem = join(work, 'dem.tif');
writeFileSync(
  dem,
  Buffer.from(geotiffBytes(withHoles(terrain(261, 203, 7, 250), [[100, 64, 8]], -9999), { noData: -9999 })),
);
const args = (out, ...more) => [
  bin,
  'tiles',
  dem,
  out,
  '--tile-size',
  '32',
  '--max-error',
  '1',
  '--workers',
  '2',
  ...more,
];

function cli(out, ...more) {
  const r = spawnSync(process.execPath, args(out, ...more), { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`CLI failed (${r.status}): ${r.stderr.slice(-2000)}`);
  return r;
}

afterAll(() => rmSync(work, { recursive: true, force: true }));

let reference;
test('the CLI writes a 3D Tiles 1.1 tileset whose GLBs validate with 0 errors', async () => {
  const out = join(work, 'one');
  const r = cli(out);
  expect(r.stdout).toMatch(/wrote \d+ tiles/);
  expect(r.stdout).toMatch(/per million samples/);
  expect(r.stdout).toMatch(/level 0: 1 tiles/);
  const tileset = JSON.parse(readFileSync(join(out, 'tileset.json'), 'utf8'));
  expect(tileset.asset.version).toBe('1.1');
  let count = 0;
  const visit = async (node, parentError) => {
    count++;
    expect(node.refine).toBe('REPLACE');
    expect(node.geometricError).toBeLessThanOrEqual(parentError);
    expect(node.boundingVolume.region).toHaveLength(6); // georeferenced (EPSG:4326)
    const bytes = new Uint8Array(readFileSync(join(out, node.content.uri)));
    const report = await validator.validateBytes(bytes);
    expect(report.issues.numErrors).toBe(0);
    for (const child of node.children ?? []) await visit(child, node.geometricError);
  };
  await visit(tileset.root, tileset.geometricError);
  // 261 x 203 samples, 32-cell tiles: levels of 9x7, 5x4, 3x2, 2x1, 1 tiles
  expect(count).toBe(63 + 20 + 6 + 2 + 1);
  reference = files(out);
});

test('a run killed halfway, started again, ends with the same files as one run', async () => {
  const out = join(work, 'killed');
  const child = spawn(process.execPath, args(out), { stdio: 'ignore' });
  // Kill it once some tiles are written but before the end.
  await new Promise((resolve, reject) => {
    const timer = setInterval(() => {
      // Counted by name only: a file the CLI renames while it is listed is counted next time.
      let n = 0;
      try {
        n = readdirSync(join(out, '.state'), { recursive: true }).filter((p) => p.endsWith('.tile')).length;
      } catch {
        // no .state yet, or a folder renamed mid-listing
      }
      if (n >= 20) {
        clearInterval(timer);
        child.kill('SIGKILL');
        resolve();
      }
    }, 20);
    child.on('exit', () => {
      clearInterval(timer);
      reject(new Error('the CLI ended before it could be killed'));
    });
  });
  await new Promise((resolve) => (child.exitCode !== null || child.signalCode ? resolve() : child.on('exit', resolve)));
  expect(existsSync(join(out, 'tileset.json'))).toBe(false);
  cli(out);
  expect(files(out)).toEqual(reference);
});

test('shards of the finer levels and then the coarse levels write the same files as one run', () => {
  const out = join(work, 'sharded');
  cli(out, '--levels', '2..4', '--shard', '0/2');
  expect(existsSync(join(out, 'tileset.json'))).toBe(false);
  cli(out, '--levels', '2..4', '--shard', '1/2');
  expect(existsSync(join(out, 'tileset.json'))).toBe(false);
  cli(out, '--levels', '0..1');
  expect(files(out)).toEqual(reference);
});

test('--format quantized-mesh writes .terrain tiles and layer.json last', () => {
  const out = join(work, 'terrain');
  const r = cli(out, '--format', 'quantized-mesh');
  expect(r.stdout).toMatch(/layer\.json written: 92 tiles/);
  const layer = JSON.parse(readFileSync(join(out, 'layer.json'), 'utf8'));
  expect(layer.format).toBe('quantized-mesh-1.0');
  // 1 arc-second cells at 138.5 E are not a tile of the geodetic grid: the DEM's own grid, zoom = level
  expect(layer.projection).toBe('restricted-lod:dem-grid');
  const terrain = Object.keys(files(out)).filter((f) => f.endsWith('.terrain'));
  expect(terrain).toHaveLength(63 + 20 + 6 + 2 + 1);
  expect(terrain).toContain('0/0/0.terrain');
  expect(terrain).toContain('4/8/9.terrain'); // the finest level's south-east tile: x 8, y 6 from the north of 16 rows
});
