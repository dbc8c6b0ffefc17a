#!/usr/bin/env node
// The package's command line: `restricted-lod tiles ...` (tiles/cli.js, docs/tiles.md).
import { runTilesCommand } from '../tiles/cli.js';

const [command, ...rest] = process.argv.slice(2);
if (command !== 'tiles') {
  process.stderr.write('usage: restricted-lod tiles <dem.tif|dem.png> <outDir> [options] (see docs/tiles.md)\n');
  process.exit(2);
}
runTilesCommand(rest).then(
  () => process.exit(0),
  (error) => {
    process.stderr.write(`restricted-lod tiles: ${error.message}\n`);
    process.exit(1);
  },
);
