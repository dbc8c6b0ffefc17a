// Vite config for the demo. Root is web/; the page also imports from ../wasm, ../dist, ../fixtures
// (and possibly ../lib), so the dev server may serve the whole repository folder.
import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

const repo = fileURLToPath(new URL('..', import.meta.url));

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './', // relative URLs: the static build works from any folder of any static server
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
      'three', 'three-mesh-bvh', 'delaunator', '@mapbox/martini',
      'three/addons/loaders/OBJLoader.js', 'three/addons/loaders/PLYLoader.js', 'three/addons/loaders/STLLoader.js',
      'three/addons/loaders/GLTFLoader.js', 'three/addons/utils/BufferGeometryUtils.js',
    ],
  },
});
