// Planar mode needs a height field: a mesh whose projection along its "up" axis is a planar
// triangulation of a disk. A user file may be z-up (GIS, CAD), y-up (glTF, most OBJ) or even x-up,
// so each axis is tried in turn by letting the library itself judge the projected mesh: building a
// Triangulation throws an Error naming the problem when the input is not valid.

// Cyclic permutations keep handedness; [a, b, c] means new (x, y, z) = old (a, b, c).
const AXES = { z: [0, 1, 2], y: [2, 0, 1], x: [1, 2, 0] };

export function projectUp(positions, axis) {
  const [a, b, c] = AXES[axis];
  if (axis === 'z') return positions;
  const out = new Float32Array(positions.length);
  for (let i = 0; i < positions.length; i += 3) {
    out[i] = positions[i + a];
    out[i + 1] = positions[i + b];
    out[i + 2] = positions[i + c];
  }
  return out;
}

/**
 * @returns {{axis: string, positions: Float32Array}} the first axis whose projection is valid
 * @throws Error with a plain sentence listing why each axis failed
 */
export function findUpAxis(lod, positions, indices, order = ['z', 'y', 'x']) {
  const reasons = [];
  for (const axis of order) {
    const projected = projectUp(positions, axis);
    let t = null;
    try {
      t = new lod.Triangulation(projected, indices, { stride: 3 });
      return { axis, positions: projected };
    } catch (err) {
      reasons.push(`seen along ${axis}: ${err?.message ?? err}`);
    } finally {
      t?.delete();
    }
  }
  const error = new Error(
    'This mesh is not a height field: seen from above along x, y or z it is never a planar triangulation ' +
      'of a disk (no overlaps, one piece, one boundary), so planar simplification cannot run on it. ' +
      `Details - ${reasons.join('; ')}.`,
  );
  error.notHeightField = true;
  throw error;
}
