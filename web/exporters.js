// Export of the level (or cut) on screen as OBJ or binary glTF (GLB), with three.js's own exporters.
// The shared vertex buffer holds every input vertex; a coarse level uses few of them, so the level
// is compacted first (only its vertices, renumbered) - the file then has the level's true size.
import * as THREE from 'three';
import { OBJExporter } from 'three/addons/exporters/OBJExporter.js';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

export function compactLevel(positions, colours, levelIndices) {
  const remap = new Map();
  const index = new Uint32Array(levelIndices.length);
  const pos = [],
    col = [];
  for (let i = 0; i < levelIndices.length; i++) {
    const v = levelIndices[i];
    let w = remap.get(v);
    if (w === undefined) {
      w = remap.size;
      remap.set(v, w);
      pos.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      if (colours) col.push(colours[3 * v], colours[3 * v + 1], colours[3 * v + 2]);
    }
    index[i] = w;
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  if (colours) g.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
  g.setIndex(new THREE.BufferAttribute(index, 1));
  g.computeVertexNormals();
  return g;
}

function download(data, filename, type) {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

function levelMesh(viewer, withColours) {
  const { geometry } = viewer;
  const colours = withColours ? (geometry.attributes.color?.array ?? null) : null; // a surface mesh may have none
  const g = compactLevel(geometry.attributes.position.array, colours, viewer.shownIndices());
  return new THREE.Mesh(g, new THREE.MeshStandardMaterial({ vertexColors: Boolean(colours), roughness: 0.9 }));
}

const shownName = (viewer) => (viewer.cutShown ? 'cut' : `level${viewer.level}`);

export function exportObj(viewer, baseName) {
  const mesh = levelMesh(viewer, false);
  download(new OBJExporter().parse(mesh), `${baseName}-${shownName(viewer)}.obj`, 'text/plain');
  mesh.geometry.dispose();
}

export async function exportGlb(viewer, baseName) {
  const mesh = levelMesh(viewer, true);
  // glTF is y-up; the view is z-up, so turn it to stand the right way in glTF viewers. The view's own
  // turn of the model comes first: a y-up surface mesh is then written as it was read.
  mesh.quaternion.setFromAxisAngle(new THREE.Vector3(1, 0, 0), -Math.PI / 2).multiply(viewer.terrain.quaternion);
  const glb = await new GLTFExporter().parseAsync(mesh, { binary: true });
  download(glb, `${baseName}-${shownName(viewer)}.glb`, 'model/gltf-binary');
  mesh.geometry.dispose();
}
