// Deliberately wrong uses of the API. tests/js/package.test.js checks that tsc reports an error on
// every line marked `// wrong` and on no other line: declarations that were `any` would report none.
// Triangulation is only a type: the class is reached as lod.Triangulation.
import { init, Triangulation } from 'restricted-lod';

const lod = await init({ wasmPath: 42 }); // wrong
await init({ wasmDir: '/opt' }); // wrong
const positions = new Float32Array(12);
const indices = new Uint32Array(6);
lod.buildHierarchy(positions, indices, { stride: 4 }); // wrong
lod.buildHierarchy(positions, indices, { maxDegre: 6 }); // wrong
lod.buildHierarchy(positions, indices, { priority: 'fast' }); // wrong
lod.buildHierarchy(positions, indices, { keepBoundary: 'yes' }); // wrong
lod.buildHierarchy(positions, indices, { onProgress: (round: string) => round }); // wrong
lod.buildHierarchy([0, 0, 0], indices); // wrong
lod.buildHierarchy(positions, 'indices'); // wrong
const h = lod.buildHierarchy(positions, indices);
const levelIndices: number[] = h.level(0).indices; // wrong
h.locate(0, 0, 0).length; // wrong
h.levelCount = 3; // wrong
const steps: string = h.stats.rounds[0]!.steps[1]!; // wrong
h.stats.maxError.toUpperCase(); // wrong
h.free(); // wrong
lod.buildHierarchy(positions, indices, { signal: true }); // wrong
h.extract({ maxErr: 1 }); // wrong
await lod.buildHierarchyAsync(positions, indices, { workers: '2' }); // wrong
const built: number = (await lod.buildHierarchyAsync(positions, indices)).levelCount.length; // wrong
h.extract({ eye: [0, 0, 0] }); // wrong
h.cut().update({ fovY: 1 }); // wrong
const t = new lod.Triangulation(positions, indices, { stride: 3, pinned: [0] }); // wrong
t.contractibility(0).k; // wrong
const moved: boolean = t.contract(0); // wrong
t.flip(0); // wrong
const count: string = t.round().contracted; // wrong
const ok: string = t.validate().ok; // wrong
const degree: string = t.degree(0); // wrong
const memory: string = lod.memoryBytes(); // wrong
new Triangulation(positions, indices); // wrong
void [levelIndices, steps, moved, count, ok, degree, memory, built];
