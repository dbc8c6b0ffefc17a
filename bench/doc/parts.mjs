// The parts of docs/benchmarks.md, in the document's order. Each is one key of docs/benchmarks.json
// (written by the benchmark that measures it, through recordParts of bench/results-file.mjs) and one
// renderer: part data -> Markdown (how it is measured, then its tables). `command` measures the part
// (with the parts it depends on), for the line the document shows while the part has no data yet.

import { terrainSection } from './terrain.mjs';
import { qualitySection } from './quality.mjs';
import { cutsSection } from './cuts.mjs';
import { surfaceSection } from './surface.mjs';
import { nativeSection } from './native.mjs';
import { contractionSection } from './contraction.mjs';
import { workersSection } from './workers.mjs';
import { tilesSection } from './tiles.mjs';

export const PARTS = [
  {
    key: 'terrain',
    title: 'Terrains: build time and memory',
    command: 'node --expose-gc bench/bench.mjs --no-surface --no-quality',
    render: terrainSection,
  },
  {
    key: 'quality',
    title: 'Terrains: quality at equal triangle counts',
    command: 'node --expose-gc bench/bench.mjs --no-surface --no-cuts',
    render: qualitySection,
  },
  {
    key: 'cuts',
    title: 'Terrains: cuts by error bound and along an orbit',
    command: 'node --expose-gc bench/bench.mjs --no-surface',
    render: cutsSection,
  },
  { key: 'workers', title: 'Builds in workers', command: 'node --expose-gc bench/workers.mjs', render: workersSection },
  {
    key: 'tiles',
    title: 'Terrain tiles',
    command: 'node bench/tiles.mjs --size 4097 --workers 2 --martini both --record',
    render: tilesSection,
  },
  {
    key: 'surface',
    title: 'Surface mode against meshoptimizer',
    command: 'npm run bench -- --surface-only',
    render: surfaceSection,
  },
  {
    key: 'native',
    title: 'Native core (Google Benchmark)',
    command: 'node bench/native-run.mjs',
    render: nativeSection,
  },
  {
    key: 'contraction',
    title: 'Single operations through wasm',
    command: 'node bench/contraction.mjs',
    render: contractionSection,
  },
];
