// User mesh files (OBJ, PLY, STL, glTF/GLB) through three.js's own loaders, flattened into one welded
// triangle list: a Float32Array of positions and a Uint32Array of indices.
// Runs in the worker: the loaders' parse() methods need no DOM for geometry.
import { BufferGeometry, Float32BufferAttribute, Mesh, Object3D } from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';

export const MESH_EXTENSIONS = ['obj', 'ply', 'stl', 'gltf', 'glb'];

function parseGltf(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', (gltf) => resolve(gltf.scene), (err) => reject(err instanceof Error ? err : new Error(String(err?.message ?? err))));
  });
}

/** Every triangle of every mesh under root, in world space, as one non-indexed position array. */
function collectTriangles(root) {
  const chunks = [];
  root.updateMatrixWorld(true);
  root.traverse((node) => {
    if (!node.isMesh || !node.geometry?.attributes?.position) return;
    // Points and lines (OBJ "l" and "p" records) have no area: skip them.
    if (node.isPoints || node.isLine) return;
    let g = node.geometry.index ? node.geometry.toNonIndexed() : node.geometry.clone();
    g.applyMatrix4(node.matrixWorld);
    chunks.push(g.attributes.position.array);
  });
  let length = 0;
  for (const c of chunks) length += c.length;
  const all = new Float32Array(length);
  let at = 0;
  for (const c of chunks) { all.set(c, at); at += c.length; }
  return all;
}

/**
 * Weld coincident corners (loaders give one vertex per face corner for STL and often for OBJ), then
 * drop triangles that became degenerate. Tolerance is relative to the mesh size so both millimetre
 * and kilometre models weld.
 */
export function weld(soup) {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(soup, 3));
  g.computeBoundingBox();
  const size = g.boundingBox.getSize(g.boundingBox.min.clone()).length();
  const welded = mergeVertices(g, Math.max(size * 1e-7, 1e-12));
  const positions = Float32Array.from(welded.attributes.position.array);
  const raw = welded.index.array;
  const indices = new Uint32Array(raw.length);
  let t = 0;
  for (let i = 0; i < raw.length; i += 3) {
    const a = raw[i], b = raw[i + 1], c = raw[i + 2];
    if (a === b || b === c || a === c) continue;
    indices[t++] = a; indices[t++] = b; indices[t++] = c;
  }
  return { positions, indices: indices.slice(0, t) };
}

/**
 * @param {string} ext  lower-case extension without dot
 * @param {ArrayBuffer} buffer
 */
export async function parseMeshFile(ext, buffer) {
  let root;
  if (ext === 'obj') {
    root = new OBJLoader().parse(new TextDecoder().decode(buffer));
  } else if (ext === 'ply' || ext === 'stl') {
    const geometry = (ext === 'ply' ? new PLYLoader() : new STLLoader()).parse(buffer);
    root = new Object3D();
    root.add(new Mesh(geometry));
  } else if (ext === 'gltf' || ext === 'glb') {
    root = await parseGltf(buffer);
  } else {
    throw new Error(`unsupported mesh format ".${ext}"`);
  }
  const soup = collectTriangles(root);
  if (soup.length === 0) throw new Error('the file has no triangles');
  return weld(soup);
}
