// Turns what the visitor picked (a bundled sample or a dropped file) into a mesh the library can take:
// { positions: Float32Array (x, y planar, z height), indices: Uint32Array, info, grid? }.
// Height-grid meshes also keep grid: { width, height, heights } (z = heights, vertex id = row * width
// + column), so that Martini can be run on the very same samples. Runs in the worker.
import { decodeTerrainRGB, gridMesh, imageRowsToGrid } from '../../lib/terrain.js';
import { decodeImage, isGreyscale, greyscaleHeights } from './terrain-image.js';
import { diamondSquare } from './fractal.js';
import { randomPointMesh } from './random-points.js';
import { parseMeshFile, MESH_EXTENSIONS } from './mesh-files.js';
import { findUpAxis } from './up-axis.js';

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
    info: { name, kind: grey ? `grey-scale heightmap ${width}x${height}` : `terrain-RGB ${width}x${height}`, unit: grey ? '' : 'm' },
  };
}

// The alternating diagonal gives the grid no preferred direction: a single one makes long straight
// ridges look stair-cased at coarse levels.
const terrainMesh = (heights, width, height, cellSize) => ({
  ...gridMesh({ width, height }, heights, { cellSize, diagonal: 'alternate' }),
  grid: { width, height, heights },
});

export async function sampleMesh({ name, size }, fujiUrl) {
  if (name === 'fuji') {
    const blob = await (await fetch(fujiUrl)).blob();
    const mesh = await imageMesh(blob, 'fuji');
    mesh.info.name = 'Mount Fuji';
    return mesh;
  }
  if (name === 'fractal') {
    const side = Number(size) || 513;
    const heights = diamondSquare(side, 20240611);
    return { ...terrainMesh(heights, side, side, 1), info: { name: `fractal ${side}x${side}`, kind: 'diamond-square', unit: '' } };
  }
  if (name === 'random') {
    const count = Number(size) || 20000;
    return { ...randomPointMesh(count), info: { name: `${count.toLocaleString('en-US')} random points`, kind: 'Delaunay (delaunator)', unit: '' } };
  }
  throw new Error(`unknown sample "${name}"`);
}

export async function fileMesh(lod, { name, buffer }) {
  const ext = (name.split('.').pop() || '').toLowerCase();
  if (IMAGE_EXTENSIONS.includes(ext)) return imageMesh(new Blob([buffer]), name);
  if (!MESH_EXTENSIONS.includes(ext)) {
    throw new Error(`"${name}": unknown file type. Use a terrain-RGB or grey-scale image (PNG), or an OBJ, PLY, STL, glTF or GLB mesh.`);
  }
  const { positions, indices } = await parseMeshFile(ext, buffer);
  // glTF is y-up by convention, so try y first there; otherwise z first (GIS, CAD, most terrain tools).
  const order = ext === 'gltf' || ext === 'glb' ? ['y', 'z', 'x'] : ['z', 'y', 'x'];
  const { axis, positions: projected } = findUpAxis(lod, positions, indices, order);
  return { positions: projected, indices, info: { name, kind: `${ext.toUpperCase()} mesh, up axis ${axis}`, unit: '', axis } };
}
