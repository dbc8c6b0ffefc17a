// User mesh files (OBJ, PLY, STL, glTF/GLB) through three.js's own loaders. Two results from one
// parse: one position-welded triangle list (Float32Array positions, Uint32Array indices) for the
// height-field test and planar mode, and the file's meshes as they are, with their UVs, normals and
// colours (parts()), for surface mode, which keeps every attribute exact (web/mesh/surface-mesh.js).
// Runs in the worker: the loaders' parse() methods need no DOM for geometry. The page parses a
// glTF file once more for its materials (web/surface-look.js), matched to the same parts through
// web/mesh/mesh-parts.js.
import { BufferGeometry, Float32BufferAttribute, Mesh, Object3D } from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';
import { KEPT_ATTRIBUTES, meshNodes, parseGltf } from './mesh-parts.js';

export const MESH_EXTENSIONS = ['obj', 'ply', 'stl', 'gltf', 'glb'];

/** Each mesh as a non-indexed geometry in world space (one triangle per three corners). */
function worldTriangles(nodes) {
  return nodes.map((node) => {
    const g = node.geometry.index ? node.geometry.toNonIndexed() : node.geometry.clone();
    g.applyMatrix4(node.matrixWorld); // positions, and normals by the normal matrix
    return g;
  });
}

function concatPositions(parts) {
  let length = 0;
  for (const g of parts) length += g.attributes.position.count * 3;
  const all = new Float32Array(length);
  let at = 0;
  for (const g of parts) {
    const p = g.attributes.position;
    for (let i = 0; i < p.count; i++, at += 3) {
      all[at] = p.getX(i);
      all[at + 1] = p.getY(i);
      all[at + 2] = p.getZ(i);
    }
  }
  return all;
}

/** Merge tolerance relative to the mesh size, so both millimetre and kilometre models weld. */
function tolerance(geometry) {
  geometry.computeBoundingBox();
  const size = geometry.boundingBox.getSize(geometry.boundingBox.min.clone()).length();
  return Math.max(size * 1e-7, 1e-12);
}

/**
 * Weld coincident corners (loaders give one vertex per face corner for STL and often for OBJ), then
 * drop triangles that became degenerate.
 */
export function weld(soup) {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(soup, 3));
  const welded = mergeVertices(g, tolerance(g));
  const positions = Float32Array.from(welded.attributes.position.array);
  const raw = welded.index.array;
  const indices = new Uint32Array(raw.length);
  let t = 0;
  for (let i = 0; i < raw.length; i += 3) {
    const a = raw[i],
      b = raw[i + 1],
      c = raw[i + 2];
    if (a === b || b === c || a === c) continue;
    indices[t++] = a;
    indices[t++] = b;
    indices[t++] = c;
  }
  return { positions, indices: indices.slice(0, t) };
}

/**
 * Which attributes the file really has: loaders invent normals where a file has none (STL always
 * gives face normals, OBJLoader computes flat ones without "vn" records), and an invented flat
 * normal would split every vertex of the mesh for nothing.
 */
function fileAttributes(ext, buffer, parts) {
  const names = new Set();
  for (const g of parts) for (const name of Object.keys(g.attributes)) if (name in KEPT_ATTRIBUTES) names.add(name);
  const inventedNormals = ext === 'stl' || (ext === 'obj' && !/^vn\s/m.test(new TextDecoder().decode(buffer)));
  if (inventedNormals) names.delete('normal');
  return [...names];
}

/**
 * Each part as an indexed geometry of Float32 attributes (position first, then `names`), corners
 * with equal attributes merged: vertices are split only where the file splits them (UV or normal
 * seams). Parts are merged one by one so that no vertex is shared between two of them (each part
 * keeps its own material). Returns { positions, indices, attributes: { name: Float32Array },
 * partVertices: vertex count per part }.
 */
function indexedParts(parts, names) {
  const merged = parts.map((g) => {
    const out = new BufferGeometry();
    out.setAttribute('position', new Float32BufferAttribute(concatPositions([g]), 3));
    const count = g.attributes.position.count;
    for (const name of names) {
      const size = KEPT_ATTRIBUTES[name],
        source = g.attributes[name];
      // A part without an attribute that others have gets neutral values: white, UV 0, flat normals.
      const array = new Float32Array(count * size).fill(name === 'color' ? 1 : 0);
      if (source) {
        for (let i = 0; i < count; i++)
          for (let k = 0; k < size && k < source.itemSize; k++) array[i * size + k] = source.getComponent(i, k);
      }
      out.setAttribute(name, new Float32BufferAttribute(array, size));
    }
    if (names.includes('normal') && !g.attributes.normal) out.computeVertexNormals();
    return mergeVertices(out, tolerance(out));
  });
  let vertices = 0,
    corners = 0;
  for (const g of merged) {
    vertices += g.attributes.position.count;
    corners += g.index.count;
  }
  const positions = new Float32Array(vertices * 3);
  const attributes = Object.fromEntries(
    names.map((name) => [name, new Float32Array(vertices * KEPT_ATTRIBUTES[name])]),
  );
  const indices = new Uint32Array(corners);
  const partVertices = [];
  let v0 = 0,
    c0 = 0;
  for (const g of merged) {
    positions.set(g.attributes.position.array, v0 * 3);
    for (const name of names) attributes[name].set(g.attributes[name].array, v0 * KEPT_ATTRIBUTES[name]);
    const index = g.index.array;
    for (let i = 0; i < index.length; i++) indices[c0 + i] = index[i] + v0;
    partVertices.push(g.attributes.position.count);
    v0 += g.attributes.position.count;
    c0 += index.length;
  }
  return { positions, indices, attributes, partVertices };
}

/**
 * @param {string} ext  lower-case extension without dot
 * @param {ArrayBuffer} buffer
 * @returns {{ welded, parts }} welded(): { positions, indices } welded by position (planar mode);
 *   parts(): the file's own vertex buffer, split at its seams (surface mode).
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
  const parts = worldTriangles(meshNodes(root));
  const soup = concatPositions(parts);
  if (soup.length === 0) throw new Error('the file has no triangles');
  // Both made on demand: a surface sample needs no position weld, a terrain no parts.
  return { welded: () => weld(soup), parts: () => indexedParts(parts, fileAttributes(ext, buffer, parts)) };
}
