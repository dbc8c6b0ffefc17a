// Types of the public API (docs/API.md) as wasm/api.js implements it. One file serves both
// entries: Node (wasm/node.js, reads the .wasm from disk) and browsers/bundlers (wasm/browser.js,
// fetches it relative to the module's URL).
/// <reference lib="esnext.disposable" />

/** x,y (stride 2) or x,y,z (stride 3) per vertex. */
export type Positions = Float32Array | Float64Array;

/** Vertex ids. A Uint32Array is used as is; other integer arrays are checked and converted. */
export type VertexIds = Uint32Array | Uint16Array | Uint8Array | Int32Array | readonly number[];

export interface InitOptions {
  /** Node entry: path of the .wasm file (default: dist/restricted-lod.node.wasm in the package). */
  wasmPath?: string;
  /** Browser/bundler entry: where to fetch the .wasm from, e.g. a CDN (default: next to the module). */
  wasmUrl?: string | URL;
  /**
   * Browser/bundler entry: where the library's own worker script (wasm/worker-web.js, bundled with
   * its imports) is served, for a bundler that does not follow `new Worker(new URL(...))`, such as
   * esbuild (default: next to the module). Its workers load the .wasm from wasmUrl too.
   */
  workerUrl?: string | URL;
}

/**
 * Loads the wasm module once. Every call, concurrent ones included, returns the same instance;
 * options are only read by the call that starts loading. A failed load is retried by the next call.
 */
export function init(options?: InitOptions): Promise<RestrictedLod>;

export interface RestrictedLod {
  /** Builds the whole hierarchy. Throws an Error naming the offending item on bad input. */
  buildHierarchy(positions: Positions, indices: VertexIds, options?: HierarchyOptions): Hierarchy;
  /**
   * The same hierarchy's build spread over workers (worker_threads in Node, module Web Workers in
   * browsers and bundlers, also from inside a worker): the mesh is cut into regions whose shared
   * vertices are locked, each simplified in its own wasm instance, and the coarse rounds run in this
   * thread. Resolves to an ordinary Hierarchy of this module. The same input and options (workers
   * included) give the same hierarchy. Rejects like buildHierarchy throws; with the signal's reason
   * when aborted; with an Error naming the worker when one dies or runs out of memory.
   */
  buildHierarchyAsync(positions: Positions, indices: VertexIds, options?: AsyncHierarchyOptions): Promise<Hierarchy>;
  /** One triangulation, operated on step by step. */
  readonly Triangulation: TriangulationConstructor;
  /** Current size of the wasm memory in bytes (it only grows, so this is also the peak). */
  memoryBytes(): number;
  /** Top of the allocator's heap in bytes: how much of the wasm memory malloc has used so far. */
  heapTopBytes(): number;
  /** The same function as the named export weldByPosition. */
  weldByPosition: typeof weldByPosition;
  /** The default of every buildHierarchy option that has one (a fresh copy). */
  defaultOptions(): Required<Pick<HierarchyOptions, DefaultedOption>>;
  /**
   * A terrain tileset, streamed: docs/tiles.md. Bad input, and a damaged DEM file (cut short,
   * an undecodable compression or sample format), reject the first next() with an Error naming
   * what is wrong; a read that fails later rejects the next() then.
   */
  buildTiles(dem: DemInput, options?: TileOptions): TileIterable;
}

/** The options of buildHierarchy that have a default. */
export type DefaultedOption =
  | 'stride' | 'mode' | 'maxNormalTurn' | 'maxDegree' | 'maxSteps' | 'keepBoundary' | 'priority'
  | 'roundFraction' | 'minVertices' | 'stopFraction' | 'maxError' | 'maxLevels';

/** A height grid in memory (row-major, row 0 north), or a GeoTIFF / PNG file's bytes, Blob or path. */
export type DemInput =
  | {
      width: number;
      height: number;
      heights: Float32Array | Float64Array | Int16Array | Uint16Array | Int32Array | Uint32Array | Uint8Array | Int8Array;
      cellSize?: number | [number, number];
      noData?: number | null;
      georeference?: Georeference | null;
    }
  | ArrayBuffer
  | Uint8Array
  | Blob
  | string;

/** Where sample (col, row) is: origin + (col, row) * resolution, in the CRS `epsg`. */
export interface Georeference {
  epsg: number | null;
  geographic: boolean;
  origin: [number, number];
  resolution: [number, number];
}

export interface TileOptions {
  /** Cells along a finest tile's edge. @default 256 */
  tileSize?: number;
  /** The finest tiles' error bound in height units; level l's is maxError * 2^(L - l). @default 1 */
  maxError?: number;
  /** Workers (default: the machine's parallelism, at most 8); 1 builds in this thread. */
  workers?: number;
  /** Sample ids (row * width + column) kept at every level in the tiles that hold them. */
  pinned?: Uint32Array | number[];
  onProgress?: (progress: { done: number; total: number; level: number; x: number; y: number }) => void;
  /** Terminates the workers; the iteration rejects with the signal's reason. */
  signal?: AbortSignal;
  /** Overrides the file's nodata value. */
  noData?: number | null;
  /** The height of a nodata corner with no valid sample along its edges. @default 0 */
  noDataFill?: number;
  /** Sample spacing for the local frame of a DEM without georeference. */
  cellSize?: number | [number, number];
  /** The share of a level's budget its edges may use. @default 0.5 */
  edgeShare?: number;
  /** A coarse tile's first cut, relative to its budget. @default 1 */
  cutRatio?: number;
  /** Only these levels [first, last]; the level below `last` must already be in `resume`. */
  levels?: [number, number];
  /** Only the subtrees under level levels[0]'s tiles numbered i modulo N: [i, N]. */
  shard?: [number, number];
  /** Tiles already built (tileState(dir)): skipped, and loaded when a parent needs them. */
  resume?: { has(level: number, x: number, y: number): boolean | Promise<boolean>; load(level: number, x: number, y: number): Tile | null | Promise<Tile | null> };
}

export interface Tile {
  level: number;
  x: number;
  y: number;
  /** The exact max vertical error against every valid DEM sample of the window, rounded up to float32. */
  geometricError: number;
  /** The same error unrounded. */
  error: number;
  /** DEM sample id (row * width + column) of each vertex, increasing. */
  samples: Uint32Array;
  /** Height of each vertex (nodata vertices filled: docs/tiles.md). */
  heights: Float32Array;
  /** Triangles over the vertices, counter-clockwise seen from above (north up). */
  indices: Uint32Array;
  /** Positions in `samples` of each side's vertices, north to south (west, east) or west to east (north, south). */
  edges: { west: Uint32Array; south: Uint32Array; east: Uint32Array; north: Uint32Array };
  /** The tile's samples, inclusive. */
  window: { col0: number; col1: number; row0: number; row1: number };
  /**
   * The DEM's slope at each vertex, [dh/dcol, dh/drow] per vertex (central differences of the four
   * samples around it, one-sided at the DEM's border and next to nodata): the writers' normals, the
   * same in every tile holding the vertex.
   */
  slopes: Float32Array;
  width: number;
  stats: Record<string, unknown>;
}

export interface TileInfo {
  width: number;
  height: number;
  cellSize: [number, number];
  tileSize: number;
  levels: number;
  finestLevel: number;
  maxError: number;
  edgeShare: number;
  noData: number | null;
  dataType: string;
  georeference: Georeference | null;
  levelRange: [number, number];
  shard?: [number, number];
}

export interface TileIterable extends AsyncIterable<Tile> {
  /** Known once the DEM is open (after the first next()); `ready` resolves to it. */
  readonly info: TileInfo | null;
  readonly ready: Promise<TileInfo>;
}

export interface TilesetSummary {
  written: number;
  tiles: number;
  triangles: number;
  complete: boolean;
  levels: Record<string, { tiles: number; triangles: number; maxError: number }>;
}

/** Where a tileset is written: files by relative path ('tiles/3/1/2.glb'), each written whole. */
export interface TileStore {
  write(path: string, bytes: Uint8Array | string): Promise<void>;
  read(path: string): Promise<Uint8Array | null>;
  readRange(path: string, start: number, length: number): Promise<Uint8Array | null>;
  has(path: string): Promise<boolean>;
  /** Drops what an interrupted run left half-written. */
  clean(): Promise<void>;
}

/** A tileset kept in memory (browsers): `files` maps each path to its bytes. */
export function memoryStore(): TileStore & { files: Map<string, Uint8Array> };

/** Writes a tileset into a directory (Node) or a store (memoryStore()): docs/tiles.md. */
export function writeTileset(tiles: TileIterable | AsyncIterable<Tile>, dir: string | TileStore, options?: { format?: '3d-tiles' | 'quantized-mesh'; info?: TileInfo }): Promise<TilesetSummary>;

/**
 * The tiles a tileset (a directory in Node, or a store) already holds, as buildTiles's `resume`:
 * a run that stopped goes on from them (docs/tiles.md "Resume").
 */
export function tileState(dir: string | TileStore): NonNullable<TileOptions['resume']>;

/**
 * A mesh whose vertices are split along UV or normal seams, welded by position for the build
 * (docs/API.md, "Meshes with UV or normal seams").
 */
export interface Weld {
  /** x, y, z per welded vertex, in the input's precision. */
  positions: Float32Array | Float64Array;
  /** The triangles as welded ids. */
  indices: Uint32Array;
  /** Pairs of welded ids: the seam edges, to pass as pinnedEdges so every seam stays closed. */
  seamEdges: Uint32Array;
  /** welded[i]: the welded id of the caller's vertex i (for pins given as caller ids). */
  welded: Uint32Array;
  /** A level's (or cut's) index buffer of welded ids as ids of the caller's vertices, chart by chart. */
  unweld(levelIndices: Uint32Array): Uint32Array;
}

/** Welds vertices at equal positions; `stride` values per vertex, x, y, z first (default 3). */
export function weldByPosition(positions: Positions, indices: Uint32Array, options?: { stride?: number }): Weld;

export interface HierarchyOptions {
  /**
   * 2 (x,y) or 3 (x,y,z). In planar mode z is a height used only for the error.
   * @default 3
   */
  stride?: 2 | 3;
  /**
   * 'planar': x, y a planar triangulation of a disk, z a height. 'surface': a triangle mesh in
   * space, closed or open, several components, defects worked round (needs stride 3). 'auto':
   * planar when x, y is a valid planar triangulation, else surface.
   * @default 'auto'
   */
  mode?: 'auto' | 'planar' | 'surface';
  /**
   * Surface mode: no new triangle's normal turns by more than this (radians, 0 < a <= pi) against
   * the one it replaces. Under priority 'index' a boundary vertex where the boundary turns by more
   * is a corner and stays; under 'error' a boundary vertex slides at any turn up to 3 radians, priced
   * by how far the border then lies from the input.
   * @default 1.5
   */
  maxNormalTurn?: number;
  /** Vertex ids present in every level. */
  pinned?: VertexIds;
  /** Pairs [a0,b0,a1,b1,...] of existing edges present in every level. */
  pinnedEdges?: VertexIds;
  /**
   * Candidates have at most this degree (integer >= 3). In surface mode under priority 'error', a
   * free contraction (one that moves nothing: a flat star, a straight border) is taken also up to
   * degree 128.
   * @default 6
   */
  maxDegree?: number;
  /**
   * k of k-step contractions allowed (integer >= 1).
   * @default 2
   */
  maxSteps?: number;
  /**
   * true: no boundary vertex moves. false: planar mode contracts boundary vertices on straight
   * runs of the boundary; surface mode slides boundary vertices along the boundary (see
   * maxNormalTurn).
   * @default false
   */
  keepBoundary?: boolean;
  /**
   * 'error': cheapest contractions first -- by the true vertical error against the input (planar
   * mode) or by the carried distance to the input in space (surface mode); 'index': geometry only,
   * deterministic vertex order, fastest.
   * @default 'error'
   */
  priority?: 'index' | 'error';
  /**
   * Under priority 'error', the share of a level a round removes (0 < f <= 1). In surface mode a
   * round may stop sooner, before contractions dearer than 1.25x the level's error. Smaller gives
   * more, finer-spaced levels; near 0.25 and above quality drops sharply.
   * @default 0.2
   */
  roundFraction?: number;
  /**
   * Stop when a level has no more than this many vertices.
   * @default 0
   */
  minVertices?: number;
  /**
   * Stop when a round would remove less than this fraction (0..1) of its level. The depth also
   * never exceeds 8 log2(n / (m + b)) + 8 levels (m pinned, b boundary vertices). In surface mode
   * this share and roundFraction's are of the level's vertices that may move (not pinned, not a
   * defect's corner), and the depth may also reach 8 log2(M / 4) levels for the M of them.
   * @default 1 / 28
   */
  stopFraction?: number;
  /**
   * Under priority 'error': no contraction whose price is above this is taken, so every level is
   * within it (planar: the exact max vertical error against the input; surface: the carried
   * distance bound). The rounds end when no contraction within it is left, or earlier as
   * stopFraction says (give stopFraction 0 to reach the bound): the coarsest level is then the
   * mesh at that error. Infinity: no bound.
   * @default Infinity
   */
  maxError?: number;
  /**
   * The most levels, the input's included: an integer >= 1, or Infinity.
   * @default Infinity
   */
  maxLevels?: number;
  /** Called after each round with the round number and the new level's vertex count. */
  onProgress?: (round: number, vertexCount: number, detail?: BuildProgressDetail) => void;
  /**
   * Aborts the build between rounds: buildHierarchy throws the signal's reason (an AbortError by
   * default) and frees everything it had built.
   */
  signal?: AbortSignal;
}

/** What buildHierarchyAsync's onProgress tells besides the round and the level's vertex count. */
export interface BuildProgressDetail {
  /** Whether the round ran in the workers (each region one), or in this thread (the coarse rounds). */
  inWorkers: boolean;
  /** In workers: each region's triangles after the round, region by region. */
  regions?: { triangles: number }[];
}

export interface AsyncHierarchyOptions extends HierarchyOptions {
  /**
   * How many workers, each with a region of the mesh: 1 builds in this thread and spawns nothing.
   * Meshes under about 20,000 triangles build in this thread whatever the number.
   * @default navigator.hardwareConcurrency or os.availableParallelism(), at most 8
   */
  workers?: number;
}

export interface Level {
  /** Triangles of this level, three input vertex ids each (a copy). */
  indices: Uint32Array;
  vertexCount: number;
  triangleCount: number;
}

export interface RoundStats {
  removed: number;
  /** Number of k-step contractions by k (only the k that occurred). */
  steps: Record<number, number>;
}

export interface HierarchyStats {
  buildMs: number;
  dagNodes: number;
  dagEdges: number;
  /** Native memory held by the hierarchy. */
  memoryBytes: number;
  /** What the build took the input for. */
  mode: 'planar' | 'surface';
  /** Surface mode: what the build worked round in the input (every level keeps these as they are). */
  repairs?: SurfaceRepairs;
  rounds: RoundStats[];
  /**
   * Planar mode: largest vertical error |z_input - z_level| over the input vertices, per level (0 at
   * level 0). Under priority 'error' the build measures it exactly (floats rounded up, never below
   * the true value); under 'index' it is computed when first read. Empty without heights (stride 2).
   * Surface mode: a bound on the distance from every input vertex to the level's surface (one-sided;
   * computed in floating point; never below the previous level's).
   */
  maxError: number[];
  levelVertexCounts: number[];
  levelTriangleCounts: number[];
  /** buildHierarchyAsync in workers: how its wall time (buildMs) divides. */
  workers?: WorkerStats;
}

export interface WorkerStats {
  /** Workers (each a region) the build ran in. */
  count: number;
  /** Time this thread waited for the regions' rounds: the parallel part. */
  regionMs: number;
  /** The rest: cutting into regions, gathering their records, the coarse rounds here. */
  serialMs: number;
  /** The largest wasm memory of any worker (this module's is lod.memoryBytes()). */
  memoryBytes: number;
}

export interface SurfaceRepairs {
  /** Triangles naming a vertex twice, left out of every level after level 0. */
  droppedTriangles: number;
  /**
   * Further copies of a triangle on the same three corners, left out of every level after level 0:
   * of each winding one copy stays, and of a pair wound both ways the one whose neighbours agree
   * with its winding (both where they agree equally, as on a double-sided sheet).
   */
  repeatedTriangles: number;
  /** Triangles with exactly collinear corners (kept; their corners never move). */
  zeroAreaTriangles: number;
  /** Edges in more than two triangles, or in two with the same direction (kept; never change). */
  cutEdges: number;
  /** Vertices whose triangles form more than one fan (one build id per fan; they never move). */
  splitVertices: number;
}

/** A mesh cut through the hierarchy: levels mixed where the bound or the view needs it. */
export interface CutResult {
  /** Its triangles, three input vertex ids each (a copy), counter-clockwise. */
  indices: Uint32Array;
  triangleCount: number;
  vertexCount: number;
  /** The cut's true maximum vertical error against the input (its triangles' errors). */
  maxError: number;
}

/** Every triangle's vertical error at most `maxError` (the mesh's height unit). */
export interface ErrorBound {
  maxError: number;
}

/** The camera part of a view: vertical field of view in radians, viewport height in pixels. */
export interface Camera {
  fovY: number;
  viewportHeight: number;
  /** Every triangle's vertical error, projected from its distance to the eye, at most this many pixels. */
  pixelError: number;
}

/** A view: the eye in the mesh's coordinates (x, y, z), and the camera. */
export interface View extends Camera {
  eye: readonly [number, number, number] | ArrayLike<number>;
}

export interface CutUpdate extends CutResult {
  /** Triangles that left or entered the cut in this update. */
  changed: number;
}

/** A cut kept between views, moved by update() rather than found again. */
export interface Cut {
  /** Moves the cut to a new eye (and, if given, camera), or to an error bound. */
  update(view: ({ eye: View['eye'] } & Partial<Camera>) | ErrorBound): CutUpdate;
  /** Frees the native memory (about 90 bytes per input vertex); see Hierarchy.delete. */
  delete(): void;
  [Symbol.dispose](): void;
}

export interface Hierarchy {
  /** Levels 0 (input) .. levelCount-1 (coarsest). */
  readonly levelCount: number;
  /** What the build took the input for (option mode). */
  readonly mode: 'planar' | 'surface';
  /** Throws a RangeError for a level outside 0..levelCount-1. */
  level(i: number): Level;
  /** Triangle [a,b,c] of that level containing (x,y), or null outside the domain. Planar mode only. */
  locate(x: number, y: number, level: number): Uint32Array | null;
  /**
   * The coarsest cut whose every triangle has vertical error at most maxError, or a view-dependent
   * cut. Needs planar mode, priority 'error' (the default) and heights; throws otherwise.
   */
  extract(bound: ErrorBound | View): CutResult;
  /** An incremental cut for a camera (defaults: 1 px, fovY 1, viewport 1080 px); call update({ eye }). */
  cut(camera?: Partial<Camera>): Cut;
  /** The coarsest level whose stats.maxError is at most e (level 0 when none is coarser). */
  levelForError(e: number): number;
  /** The finest level with at most n triangles (level 0 when none has so few). */
  levelForTriangles(n: number): number;
  readonly stats: HierarchyStats;
  /**
   * Frees the native memory; the object cannot be used afterwards. A hierarchy that is garbage-
   * collected without it is freed then, with a one-time console warning.
   */
  delete(): void;
  /** The same as delete(), for `using h = lod.buildHierarchy(...)`. */
  [Symbol.dispose](): void;
}

export interface TriangulationOptions {
  stride?: 2 | 3;
  keepBoundary?: boolean;
}

export interface RoundOptions {
  maxDegree?: number;
  maxSteps?: number;
}

export interface Contractibility {
  /** Smallest k of a k-step contraction found. */
  k: number;
  /** Neighbour that v moves onto. */
  target: number;
  /** Number of edge flips the plan needs. */
  flips: number;
  /** Link vertices whose edges the plan flips. */
  flipped: number[];
}

export interface ContractionResult {
  k: number;
  target: number;
  flips: number;
}

export interface RoundResult {
  contracted: Uint32Array;
  /** targets[i] is the vertex that contracted[i] moved onto. */
  targets: Uint32Array;
  /** steps[i] is the k of contracted[i]'s contraction. */
  steps: Uint32Array;
}

export interface ValidationResult {
  ok: boolean;
  message: string;
}

export interface TriangulationConstructor {
  new (positions: Positions, indices: VertexIds, options?: TriangulationOptions): Triangulation;
  readonly prototype: Triangulation;
}

export interface Triangulation {
  /** Alive vertex count. */
  readonly vertexCount: number;
  /** Alive triangle count. */
  readonly triangleCount: number;
  /** Current triangles (ids of the input vertices). */
  indices(): Uint32Array;
  /** 0 for a removed or unused vertex. */
  degree(v: number): number;
  isBoundary(v: number): boolean;
  /** Neighbours of v in counter-clockwise order. */
  link(v: number): Uint32Array;
  /** Neighbours onto which v is 1-step contractible (empty for a removed vertex). */
  oneStepTargets(v: number): Uint32Array;
  /** null when v cannot be contracted (removed, pinned, a boundary corner, a kept boundary, no plan). */
  contractibility(v: number): Contractibility | null;
  /** Performs the contraction; throws when v cannot be contracted. */
  contract(v: number): ContractionResult;
  /** Flips edge (a, b); false when (a, b) is not an edge or cannot be flipped. */
  flip(a: number, b: number): boolean;
  pin(ids: VertexIds): void;
  /** Pairs [a0,b0,a1,b1,...] of existing edges. */
  pinEdges(pairs: VertexIds): void;
  /** One round of independent contractions. */
  round(options?: RoundOptions): RoundResult;
  /** Exact planarity and consistency check. */
  validate(): ValidationResult;
  /** Frees the native memory; the object cannot be used afterwards (see Hierarchy.delete). */
  delete(): void;
  /** The same as delete(), for `using t = new lod.Triangulation(...)`. */
  [Symbol.dispose](): void;
}
