// How a surface-mode mesh looks: its materials. A glTF/GLB file keeps its own (the page parses the
// file once more for them, as the worker keeps only geometry; web/mesh/mesh-parts.js numbers the
// parts the same way on both sides). A mesh with UVs but no texture of its own (an OBJ such as
// Spot) gets a generated checker, so that one can see the texture stay in place from level to
// level; anything else a plain clay colour. Flat shading unless the file has its own normals:
// then the levels keep the input's normals, and coarse levels look smoother than their triangles.
import * as THREE from 'three';
import { meshNodes, parseGltf } from './mesh/mesh-parts.js';

// Every surface material draws both sides (open meshes, holes) and sits behind the wireframe.
const COMMON = { side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 };

/**
 * A 1024 px checker of 16 x 16 squares whose hue runs with u and brightness with v, with grid lines:
 * a seam that slid, or a triangle mapped from the wrong side of one, shows as a break in the pattern.
 */
function checkerTexture() {
  const size = 1024,
    cells = 16,
    cell = size / cells;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const ctx = canvas.getContext('2d');
  for (let j = 0; j < cells; j++) {
    for (let i = 0; i < cells; i++) {
      const dark = (i + j) % 2 === 1;
      ctx.fillStyle = `hsl(${Math.round((i / cells) * 300)}, 65%, ${dark ? 30 + j * 1.5 : 62 + j * 1.5}%)`;
      ctx.fillRect(i * cell, j * cell, cell, cell);
    }
  }
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.85)';
  ctx.lineWidth = 3;
  for (let k = 0; k <= cells; k++) {
    ctx.beginPath();
    ctx.moveTo(k * cell, 0);
    ctx.lineTo(k * cell, size);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(0, k * cell);
    ctx.lineTo(size, k * cell);
    ctx.stroke();
  }
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.anisotropy = 4;
  return texture;
}

/** A glTF file's materials, one per part (null when it cannot be read: the defaults are used). */
export async function gltfMaterials(buffer) {
  try {
    const root = await parseGltf(buffer);
    return meshNodes(root).map((node) => (Array.isArray(node.material) ? node.material[0] : node.material));
  } catch {
    return null; // the worker parses the same file and reports what is wrong with it
  }
}

/**
 * The look of a surface mesh from the worker ({ attributes, partVertices, info }), with the file's
 * own materials when it has them (one per part). Returns { material (one, or one per part),
 * textured, source: 'file' | 'checker' | 'plain', dispose() }.
 */
export function surfaceLook(mesh, fileMaterials = null) {
  const { attributes } = mesh;
  const flatShading = !attributes.normal;
  const owned = [];
  const own = (m) => {
    owned.push(m);
    return m;
  };
  let materials, source;
  if (fileMaterials && fileMaterials.length === mesh.partVertices.length) {
    source = 'file';
    materials = fileMaterials.map((m) => {
      const copy = own(m.clone()); // the file's material, with the page's depth offset for the wireframe
      Object.assign(copy, COMMON, { side: m.side });
      if (!attributes.color) copy.vertexColors = false; // colours the worker did not keep would draw black
      return copy;
    });
  } else if (attributes.uv) {
    source = 'checker';
    const map = checkerTexture();
    materials = [
      own(
        new THREE.MeshStandardMaterial({
          ...COMMON,
          map,
          flatShading,
          roughness: 0.75,
          metalness: 0,
          vertexColors: Boolean(attributes.color),
        }),
      ),
    ];
  } else {
    source = 'plain';
    materials = [
      own(
        new THREE.MeshStandardMaterial({
          ...COMMON,
          color: 0xd8c8b4,
          flatShading,
          roughness: 0.8,
          metalness: 0,
          vertexColors: Boolean(attributes.color),
        }),
      ),
    ];
  }
  const material = materials.length === 1 ? materials[0] : materials;
  return {
    material,
    textured: materials.some((m) => m.map),
    source,
    dispose() {
      // Textures too: the checker is made per mesh, and a file's come from a parse of its own.
      for (const m of owned) {
        for (const value of Object.values(m)) if (value?.isTexture) value.dispose();
        m.dispose();
      }
    },
  };
}
