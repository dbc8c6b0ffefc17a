// A typed tour of the whole public API. It must type-check under `strict` (tests/js/package.test.js
// runs tsc on it); each @ts-expect-error line must be an error, so types that were `any` would fail.
import { init, writeTileset, tileState } from 'restricted-lod';
import type {
  AsyncHierarchyOptions,
  BuildProgressDetail,
  Contractibility,
  Cut,
  CutResult,
  CutUpdate,
  Hierarchy,
  HierarchyOptions,
  HierarchyStats,
  InitOptions,
  Level,
  RestrictedLod,
  RoundResult,
  Tile,
  TileInfo,
  TileOptions,
  Triangulation,
  WorkerStats,
} from 'restricted-lod';

const nodeOptions: InitOptions = { wasmPath: '/opt/restricted-lod.node.wasm' };
const cdnOptions: InitOptions = { wasmUrl: new URL('https://cdn.example.com/restricted-lod.web.wasm') };
void nodeOptions;
void cdnOptions;

async function main(): Promise<number> {
  const lod: RestrictedLod = await init();
  const defaults = lod.defaultOptions();
  const roundShare: number = defaults.roundFraction;
  const order: 'index' | 'error' = defaults.priority;
  void roundShare;
  void order;
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
  const indices = new Uint32Array([0, 1, 2, 0, 2, 3]);

  const options: HierarchyOptions = {
    stride: 3,
    pinned: new Uint32Array([0]),
    pinnedEdges: [0, 1],
    maxDegree: 6,
    maxSteps: 2,
    keepBoundary: false,
    priority: 'error',
    minVertices: 0,
    stopFraction: 1 / 28,
    maxLevels: Infinity,
    onProgress: (round: number, vertexCount: number) => void (round + vertexCount),
  };
  const h: Hierarchy = lod.buildHierarchy(positions, indices, options);
  const last: Level = h.level(h.levelCount - 1);
  const firstIndex: number = last.indices[0] ?? 0;
  const counts: number = last.vertexCount + last.triangleCount + firstIndex;
  const hit: Uint32Array | null = h.locate(0.5, 0.25, 0);
  if (hit !== null) hit.forEach((v) => v + 1);
  const stats: HierarchyStats = h.stats;
  const stepsOf1: number | undefined = stats.rounds[0]?.steps[1];
  const total: number =
    stats.buildMs + stats.dagNodes + stats.dagEdges + stats.memoryBytes + (stepsOf1 ?? 0) +
    stats.maxError.reduce((a, b) => Math.max(a, b), 0) + (stats.levelVertexCounts[0] ?? 0) +
    (stats.levelTriangleCounts[0] ?? 0) + (stats.rounds[0]?.removed ?? 0);
  h.delete();

  const t: Triangulation = new lod.Triangulation(new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]), indices, {
    stride: 2,
    keepBoundary: true,
  });
  const isTriangulation: boolean = t instanceof lod.Triangulation;
  const degree: number = t.degree(0);
  const boundary: boolean = t.isBoundary(0);
  const link: Uint32Array = t.link(0);
  const targets: Uint32Array = t.oneStepTargets(0);
  const c: Contractibility | null = t.contractibility(0);
  if (c) {
    const done: { k: number; target: number; flips: number } = t.contract(0);
    void (done.k + done.target + done.flips + c.k + c.target + c.flips + c.flipped.length);
  }
  const flipped: boolean = t.flip(0, 2);
  t.pin([1]);
  t.pin(new Uint32Array([2]));
  t.pinEdges(new Uint32Array([1, 2]));
  const r: RoundResult = t.round({ maxDegree: 6, maxSteps: 2 });
  t.round();
  const { ok, message }: { ok: boolean; message: string } = t.validate();
  const all: Uint32Array = t.indices();
  const alive: number = t.vertexCount + t.triangleCount;
  t.delete();

  // Cuts: by error bound, by view, incrementally.
  const byError: CutResult = h.extract({ maxError: 5 });
  const byView: CutResult = h.extract({ eye: [1, 2, 3], fovY: 0.8, viewportHeight: 900, pixelError: 1 });
  const cut: Cut = h.cut({ pixelError: 2 });
  const moved: CutUpdate = cut.update({ eye: [0, 0, 10] });
  void (byError.maxError + byView.triangleCount + moved.changed + moved.indices.length + h.levelForError(2) + h.levelForTriangles(100));
  cut.delete();

  // `using` frees at the end of the block (Symbol.dispose).
  {
    using disposed = lod.buildHierarchy(positions, indices, { signal: new AbortController().signal });
    using steps = new lod.Triangulation(positions, indices);
    void (disposed.levelCount + steps.vertexCount);
  }

  // Wrong uses that the declarations must reject.
  // @ts-expect-error stride is 2 or 3
  lod.buildHierarchy(positions, indices, { stride: 4 });
  // @ts-expect-error unknown option
  lod.buildHierarchy(positions, indices, { maxDegre: 6 });
  // @ts-expect-error priority is 'index' or 'error'
  lod.buildHierarchy(positions, indices, { priority: 'fast' });
  // @ts-expect-error positions are a Float32Array or Float64Array
  lod.buildHierarchy([0, 0, 0], indices);
  // @ts-expect-error locate may return null
  h.locate(0, 0, 0).length;
  // @ts-expect-error contractibility may return null
  t.contractibility(0).k;
  // @ts-expect-error levelCount is read-only
  h.levelCount = 3;

  return counts + total + degree + link.length + targets.length + r.contracted.length + all.length + alive +
    Number(ok) + message.length + Number(boundary) + Number(flipped) + Number(isTriangulation) + lod.memoryBytes() +
    lod.heapTopBytes();
}

async function inWorkers(): Promise<number> {
  const lod = await init({ workerUrl: new URL('https://cdn.example.com/worker-web.js') });
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
  const indices = new Uint32Array([0, 1, 2, 0, 2, 3]);
  let regions = 0;
  const options: AsyncHierarchyOptions = {
    workers: 2,
    pinned: [0],
    onProgress: (round: number, vertexCount: number, detail?: BuildProgressDetail) => {
      if (detail?.inWorkers) regions = detail.regions?.length ?? 0;
      void (round + vertexCount);
    },
  };
  const h: Hierarchy = await lod.buildHierarchyAsync(positions, indices, options);
  // @ts-expect-error workers is a number
  await lod.buildHierarchyAsync(positions, indices, { workers: 'all' });
  // @ts-expect-error it returns a promise, not a hierarchy
  void lod.buildHierarchyAsync(positions, indices).levelCount;
  const split: WorkerStats | undefined = h.stats.workers;
  const levels = h.levelCount + regions + (split ? split.serialMs / (split.serialMs + split.regionMs) : 0) + (split?.count ?? 1);
  h.delete();
  return levels;
}

async function tiles(): Promise<number> {
  const lod = await init();
  const options: TileOptions = { tileSize: 256, maxError: 1, workers: 2, pinned: new Uint32Array([5]), onProgress: (p) => void p.done, signal: new AbortController().signal };
  const iterable = lod.buildTiles({ width: 3, height: 3, heights: new Float32Array(9), cellSize: [10, 10], noData: -9999 }, options);
  let triangles = 0;
  for await (const tile of iterable) {
    const t: Tile = tile;
    triangles += t.indices.length / 3 + t.samples.length + t.edges.west.length + t.level + t.x + t.y + t.geometricError + t.heights[0];
  }
  const info: TileInfo = await iterable.ready;
  const summary = await writeTileset(lod.buildTiles('dem.tif', { resume: tileState('out') }), 'out', { format: '3d-tiles' });
  // @ts-expect-error the formats are '3d-tiles' and 'quantized-mesh'
  await writeTileset(iterable, 'out', { format: 'obj' });
  // @ts-expect-error tileSize is a number
  lod.buildTiles('dem.tif', { tileSize: '256' });
  return triangles + info.levels + summary.written;
}

void main();
void tiles();
void inWorkers();
