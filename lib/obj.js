// A small OBJ reader for tests, benchmarks and the demo: positions and faces, optionally texture
// coordinates. Pure ESM without dependencies (Node and browser alike).

/**
 * Parses OBJ text. Faces with more than three corners are split into fans; negative indices count
 * from the end. `split`:
 *   'position'   (default) one vertex per `v` line: indices name positions;
 *   'attributes' one vertex per distinct v/vt/vn corner, as glTF stores meshes: a position used with
 *                two UVs becomes two vertices (a seam), and `uvs` holds each vertex's UV.
 * Returns { positions: Float32Array (x, y, z per vertex), indices: Uint32Array, uvs: Float32Array | null }.
 */
export function parseObj(text, { split = 'position' } = {}) {
  const v = [],
    vt = [];
  const corners = []; // [position, uv, normal] per triangle corner
  for (const raw of text.split('\n')) {
    const line = raw.trim();
    if (line.startsWith('v ')) {
      const p = line.split(/\s+/);
      v.push(+p[1], +p[2], +p[3]);
    } else if (line.startsWith('vt ')) {
      const p = line.split(/\s+/);
      vt.push(+p[1], +p[2]);
    } else if (line.startsWith('f ')) {
      const face = line
        .split(/\s+/)
        .slice(1)
        .map((corner) => {
          const [p, t, n] = corner.split('/').map((s) => (s ? parseInt(s, 10) : NaN));
          const resolve = (i, count) => (Number.isNaN(i) ? -1 : i < 0 ? count + i : i - 1);
          return [resolve(p, v.length / 3), resolve(t, vt.length / 2), resolve(n, 0)];
        });
      for (let k = 1; k + 1 < face.length; k++) corners.push(face[0], face[k], face[k + 1]);
    }
  }
  if (split === 'position') {
    return { positions: new Float32Array(v), indices: Uint32Array.from(corners, (c) => c[0]), uvs: null };
  }
  if (split !== 'attributes') throw new RangeError(`parseObj: split must be 'position' or 'attributes', got ${split}`);
  const ids = new Map();
  const positions = [],
    uvs = [];
  const indices = new Uint32Array(corners.length);
  corners.forEach((c, i) => {
    const key = `${c[0]}/${c[1]}/${c[2]}`;
    let id = ids.get(key);
    if (id === undefined) {
      id = ids.size;
      ids.set(key, id);
      positions.push(v[3 * c[0]], v[3 * c[0] + 1], v[3 * c[0] + 2]);
      uvs.push(c[1] >= 0 ? vt[2 * c[1]] : 0, c[1] >= 0 ? vt[2 * c[1] + 1] : 0);
    }
    indices[i] = id;
  });
  return { positions: new Float32Array(positions), indices, uvs: new Float32Array(uvs) };
}
