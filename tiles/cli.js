// `restricted-lod tiles <dem.tif|dem.png> <outDir> [options]` (docs/tiles.md "Command line"): builds
// the tileset in workers and writes it, resuming from the tiles a previous run left in outDir.
// Progress goes to stderr (one redrawn line on a terminal, a line every few seconds otherwise), the
// summary to stdout.

import { init, writeTileset, tileState } from '../wasm/node.js';

const USAGE = `usage: restricted-lod tiles <dem.tif|dem.png> <outDir> [--tile-size N] [--max-error E] [--workers N]
       [--format 3d-tiles|quantized-mesh] [--levels a..b] [--shard i/N]`;

function parseArgs(argv) {
  const positional = [];
  const o = { format: '3d-tiles' };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--')) {
      positional.push(a);
      continue;
    }
    const [name, inline] = a.slice(2).split('=');
    const value = inline ?? argv[++i];
    if (value === undefined) throw new Error(`--${name} needs a value\n${USAGE}`);
    const number = () => {
      const n = Number(value);
      if (!Number.isFinite(n)) throw new Error(`--${name}: not a number: ${value}`);
      return n;
    };
    if (name === 'tile-size') o.tileSize = number();
    else if (name === 'max-error') o.maxError = number();
    else if (name === 'workers') o.workers = number();
    else if (name === 'format') o.format = value;
    else if (name === 'levels') {
      const m = /^(\d+)\.\.(\d+)$/.exec(value);
      if (!m) throw new Error(`--levels must be a..b (for example 0..3), got ${value}`);
      o.levels = [Number(m[1]), Number(m[2])];
    } else if (name === 'shard') {
      const m = /^(\d+)\/(\d+)$/.exec(value);
      if (!m) throw new Error(`--shard must be i/N (for example 0/4), got ${value}`);
      o.shard = [Number(m[1]), Number(m[2])];
    } else throw new Error(`unknown option --${name}\n${USAGE}`);
  }
  if (positional.length !== 2) throw new Error(USAGE);
  return { dem: positional[0], out: positional[1], options: o };
}

function progressReporter(stream) {
  const tty = !!stream.isTTY;
  const started = Date.now();
  let last = 0;
  return ({ done, total }) => {
    const now = Date.now();
    if (!tty && now - last < 5000 && done < total) return;
    last = now;
    const width = 30;
    const filled = Math.round((width * done) / Math.max(1, total));
    const seconds = ((now - started) / 1000).toFixed(0);
    const line = `[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${done}/${total} tiles ${seconds} s`;
    stream.write(tty ? `\r${line}` : `${line}\n`);
  };
}

export async function runTilesCommand(argv, { stdout = process.stdout, stderr = process.stderr } = {}) {
  const { dem, out, options } = parseArgs(argv);
  const { format, ...buildOptions } = options;
  const lod = await init();
  const started = Date.now();
  const progress = progressReporter(stderr);
  const tiles = lod.buildTiles(dem, { ...buildOptions, resume: tileState(out), onProgress: progress });
  const summary = await writeTileset(tiles, out, { format });
  if (stderr.isTTY) stderr.write('\n');
  const info = tiles.info;
  const seconds = (Date.now() - started) / 1000;
  const samples = info.width * info.height;
  const lines = [
    `${dem}: ${info.width} x ${info.height} samples, ${info.levels} levels of ${info.tileSize}-cell tiles`,
    `wrote ${summary.written} tiles (${summary.triangles} triangles) in ${seconds.toFixed(1)} s, ${(seconds / (samples / 1e6)).toFixed(2)} s per million samples`,
    ...Object.entries(summary.levels).map(
      ([l, s]) =>
        `  level ${l}: ${s.tiles} tiles, ${s.triangles} triangles, max error ${s.maxError.toPrecision(4)} (budget ${info.maxError * 2 ** (info.finestLevel - l)})`,
    ),
    summary.complete
      ? `${format === 'quantized-mesh' ? 'layer.json' : 'tileset.json'} written: ${summary.tiles} tiles in ${out}`
      : `tileset not complete yet (${summary.tiles} tiles so far): run the remaining levels or shards`,
  ];
  stdout.write(`${lines.join('\n')}\n`);
  return summary;
}
