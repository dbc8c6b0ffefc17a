// What the worker and the page agree on about a mesh file's parts (its triangle meshes): how they
// are found and numbered, and which vertex attributes surface mode keeps. The worker takes the
// geometry (web/mesh/mesh-files.js), the page a glTF file's materials (web/surface-look.js), each
// from its own parse of the same file, so both must walk the file the same way: through here.
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

/** The vertex attributes surface mode carries along (besides position), with their sizes. */
export const KEPT_ATTRIBUTES = { normal: 3, uv: 2, uv1: 2, color: 3 };

export function parseGltf(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(
      buffer,
      '',
      (gltf) => resolve(gltf.scene),
      (err) => reject(err instanceof Error ? err : new Error(String(err?.message ?? err))),
    );
  });
}

/** The triangle meshes under root, in traversal order: part i of the file is meshNodes(root)[i]. */
export function meshNodes(root) {
  const nodes = [];
  root.updateMatrixWorld(true);
  root.traverse((node) => {
    // Points and lines (OBJ "l" and "p" records) have no area: skip them.
    if (!node.isMesh || node.isPoints || node.isLine || !node.geometry?.attributes?.position) return;
    nodes.push(node);
  });
  return nodes;
}
