// Vite config for the demo. Root is web/; the page also imports from ../wasm, ../dist, ../fixtures
// (and possibly ../lib), so the dev server may serve the whole repository folder.
import { defineConfig } from 'vite';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const repo = fileURLToPath(new URL('..', import.meta.url));

// The tileset mode's bundled tileset is generated, not committed (scripts/demo-tileset.mjs): built
// before the server starts or the build runs, into build/demo-public/, Vite's public folder (served
// at the page's root, copied into web/dist). A child process: the library's Node entry loads its
// wasm and worker files by path, which bundling the config would break. Up to date: it returns at once.
function demoTileset() {
  return {
    name: 'demo-tileset',
    buildStart: () =>
      new Promise((resolve, reject) => {
        const child = spawn(process.execPath, [`${repo}scripts/demo-tileset.mjs`], {
          cwd: repo,
          stdio: ['ignore', 'inherit', 'pipe'],
        });
        let stderr = '';
        child.stderr.on('data', (chunk) => {
          stderr += chunk;
        });
        child.on('exit', (code) =>
          code === 0 ? resolve() : reject(new Error(`scripts/demo-tileset.mjs failed (${code}):\n${stderr}`)),
        );
      }),
  };
}

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './', // relative URLs: the static build works from any folder of any static server
  publicDir: fileURLToPath(new URL('../build/demo-public', import.meta.url)),
  plugins: [demoTileset()],
  // The browser test sets DEMO_NO_HMR: files edited while it runs (other work in the repository,
  // a rebuilt dist/) must not reload the page under it.
  server: { fs: { allow: [repo] }, hmr: !process.env.DEMO_NO_HMR },
  worker: { format: 'es' }, // the worker is a module worker with imports
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 2000,
  },
  optimizeDeps: {
    // The worker's dependencies are found late; list them so the first visit does not reload.
    include: [
      'three',
      'three-mesh-bvh',
      'delaunator',
      '@mapbox/martini',
      'three/addons/loaders/OBJLoader.js',
      'three/addons/loaders/PLYLoader.js',
      'three/addons/loaders/STLLoader.js',
      'three/addons/loaders/GLTFLoader.js',
      'three/addons/utils/BufferGeometryUtils.js',
      '3d-tiles-renderer',
      '3d-tiles-renderer/plugins',
      'geotiff',
      'fast-png',
    ],
  },
});
