// Turns what the visitor picked (a bundled sample or a dropped file) into a mesh the library can take.
// A height field: { positions: Float32Array (x, y planar, z height), indices: Uint32Array, info, grid? }
// for planar mode. Height-grid meshes also keep grid: { width, height, heights } (z = heights, vertex
// id = row * width + column), so that Martini can be run on the very same samples. A mesh file that
// is no height field along any axis (the bunny, a cow) is a surface mesh (web/mesh/surface-mesh.js),
// with info.mode 'surface'. Runs in the worker.
import { decodeTerrainRGB, gridMesh, imageRowsToGrid } from '../../lib/terrain.js';
import { decodeImage, isGreyscale, greyscaleHeights } from './terrain-image.js';
import { diamondSquare } from './fractal.js';
import { randomPointMesh } from './random-points.js';
import { parseMeshFile, MESH_EXTENSIONS } from './mesh-files.js';
import { findUpAxis } from './up-axis.js';
import { surfaceMesh } from './surface-mesh.js';
import { checkPngEnd } from '../../tiles/dem-check.js';

// Ground size of one pixel of the fuji tile. It is a 512 px (@2x) Mapbox tile; at zoom 12 and
// latitude 35.4 deg that is about 15.6 m. Only the look depends on it (the vertical scale).
const FUJI_CELL_METRES = 15.6;

const IMAGE_EXTENSIONS = ['png', 'jpg', 'jpeg', 'webp', 'bmp', 'gif'];

async function imageMesh(blob, name) {
  const { rgba, width, height } = await decodeImage(blob);
  const grey = isGreyscale(rgba);
  const raster = grey ? greyscaleHeights(rgba, width, height) : decodeTerrainRGB(rgba, width, height);
  const cellSize = grey ? 1 : FUJI_CELL_METRES;
  return {
    ...terrainMesh(imageRowsToGrid(raster, width, height), width, height, cellSize),
    info: {
      name,
      kind: grey ? `grey-scale heightmap ${width}x${height}` : `terrain-RGB ${width}x${height}`,
      unit: grey ? '' : 'm',
    },
  };
}

// The alternating diagonal gives the grid no preferred direction: a single one makes long straight
// ridges look stair-cased at coarse levels.
const terrainMesh = (heights, width, height, cellSize) => ({
  ...gridMesh({ width, height }, heights, { cellSize, diagonal: 'alternate' }),
  grid: { width, height, heights },
});

// The 3D samples: OBJ files in fixtures/ (the page passes their URLs), all y-up.
const SURFACE_SAMPLES = {
  bunny: { title: 'Stanford bunny', file: 'stanford-bunny.obj' },
  spot: { title: 'Spot the cow', file: 'web-spot.obj' },
  fandisk: { title: 'Fandisk', file: 'fandisk.obj' },
};

async function fetchOk(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`could not fetch ${url}: HTTP ${response.status}`);
  return response;
}

export async function sampleMesh(lod, { name, size }, sampleUrls) {
  if (SURFACE_SAMPLES[name]) {
    const { title, file } = SURFACE_SAMPLES[name];
    const buffer = await (await fetchOk(sampleUrls[name])).arrayBuffer();
    const mesh = await fileMesh(lod, { name: file, buffer }, { surface: true });
    mesh.info.name = title;
    return mesh;
  }
  if (name === 'fuji') {
    const blob = await (await fetchOk(sampleUrls.fuji)).blob();
    const mesh = await imageMesh(blob, 'fuji');
    mesh.info.name = 'Mount Fuji';
    return mesh;
  }
  if (name === 'fractal') {
    const side = Number(size) || 513;
    const heights = diamondSquare(side, 20240611);
    return {
      ...terrainMesh(heights, side, side, 1),
      info: { name: `fractal ${side}x${side}`, kind: 'diamond-square', unit: '' },
    };
  }
  if (name === 'random') {
    const count = Number(size) || 20000;
    return {
      ...randomPointMesh(count),
      info: { name: `${count.toLocaleString('en-US')} random points`, kind: 'Delaunay (delaunator)', unit: '' },
    };
  }
  throw new Error(`unknown sample "${name}"`);
}

/** options.surface: the mesh is known not to be a height field (skips the up-axis search). */
export async function fileMesh(lod, { name, buffer }, { surface = false } = {}) {
  const ext = (name.split('.').pop() || '').toLowerCase();
  if (IMAGE_EXTENSIONS.includes(ext)) {
    // The browser's decoder draws a PNG cut short as far as it goes: refuse it instead of building
    // a terrain from a partly blank image.
    const bytes = new Uint8Array(buffer);
    if (bytes[0] === 0x89 && bytes[1] === 0x50 && bytes[2] === 0x4e && bytes[3] === 0x47)
      checkPngEnd(bytes, `"${name}"`);
    return imageMesh(new Blob([buffer]), name);
  }
  if (!MESH_EXTENSIONS.includes(ext)) {
    throw new Error(
      `"${name}": unknown file type. Use a terrain-RGB or grey-scale image (PNG), or an OBJ, PLY, STL, glTF or GLB mesh.`,
    );
  }
  const parsed = await parseMeshFile(ext, buffer);
  // glTF is y-up by convention, so try y first there; otherwise z first (GIS, CAD, most terrain tools).
  const order = ext === 'gltf' || ext === 'glb' ? ['y', 'z', 'x'] : ['z', 'y', 'x'];
  if (!surface) {
    const { positions, indices } = parsed.welded();
    try {
      const { axis, positions: projected } = findUpAxis(lod, positions, indices, order);
      return {
        positions: projected,
        indices,
        info: { name, kind: `${ext.toUpperCase()} mesh, up axis ${axis}`, unit: '', axis },
      };
    } catch (err) {
      if (!err?.notHeightField) throw err;
      // Not a height field along any axis: built in space instead (surface mode).
    }
  }
  // Which way is up is only a matter of looking at it here: STL (3D printing, CAD) is z-up, glTF,
  // OBJ and PLY usually y-up.
  const up = ext === 'stl' ? 'z' : 'y';
  return surfaceMesh(lod, parsed.parts(), {
    name,
    kind: `${ext.toUpperCase()} mesh, surface mode (not a height field)`,
    unit: '',
    up,
  });
}
