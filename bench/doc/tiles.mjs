// docs/benchmarks.md, tiles part: buildTiles on a generated DEM (time, memory) and its finest tiles
// against Martini's on the same windows (bench/tiles.mjs --record).

import { table } from './markdown.mjs';

const mib = (bytes) => `${(bytes / 2 ** 20).toFixed(0)} MiB`;

function how(b) {
  return `\`lod.buildTiles\` on a generated ${b.size}² DEM held in memory (${(b.samples / 1e6).toFixed(1)}M samples, tile size
${b.tileSize}, max error ${b.maxError}) with ${b.workers} workers, every tile consumed as it is yielded: the wall time of
the whole tileset, per million samples, and the largest wasm memory, JavaScript heap and array buffers
of any worker after any tile; peak RSS is the whole process (the caller, the DEM and every worker).
*Martini*: for each finest tile with a full (2^k+1)² window, the coarsest \`@mapbox/martini\` mesh of the
same window whose error, measured exactly against every sample (tiles/measure.js), is within our tile's
(a search over Martini's threshold); the ratio is our triangles over Martini's, summed over the tiles.`;
}

export function tilesSection(part) {
  const b = part.build;
  const build = table(
    [
      'DEM',
      'workers',
      'tiles',
      'triangles',
      'seconds',
      's / M samples',
      'per worker: wasm / heap / buffers',
      'peak RSS',
    ],
    [
      [
        b.dem,
        String(b.workers),
        b.tiles.toLocaleString('en-US'),
        b.triangles.toLocaleString('en-US'),
        b.seconds.toFixed(1),
        b.secondsPerMillion.toFixed(2),
        `${mib(b.perWorker.wasmBytes)} / ${mib(b.perWorker.heapBytes)} / ${mib(b.perWorker.arrayBufferBytes)}`,
        mib(b.peakRssBytes),
      ],
    ],
  );
  const martini = table(
    ['DEM', 'tile size', 'finest tiles', 'ours', 'Martini', 'ratio'],
    part.martini.map((m) => [
      m.dem,
      String(m.tileSize),
      String(m.tiles),
      m.ours.toLocaleString('en-US'),
      m.martini.toLocaleString('en-US'),
      `${m.ratio.toFixed(3)}×`,
    ]),
  );
  return `${how(b)}\n\n${build}\n\n${martini}`;
}
