// Vertical error of a simplified terrain mesh against the height grid it came from.
//
// The simplified mesh is any index buffer into any vertex positions (ours and meshoptimizer's index
// the full grid's vertex buffer, Martini makes its own), so nothing is assumed about vertex ids:
// each triangle is rasterized over the grid points inside its bounding box, and each grid point
// gets the height the triangle interpolates there. The cost is O(grid points + triangles) for
// meshes without extreme slivers, since the bounding boxes then overlap only O(1) times.

// Relative slack on barycentric coordinates so that grid points on an edge or a vertex count as
// inside both neighbouring triangles despite float32 positions (inclusive edges).
const INSIDE_EPS = 1e-7;

/**
 * Calls visit(t, p, e) for every grid point p that triangle t (index into the triangles) covers,
 * with e = |z_input - z_triangle| there. Grid points on an edge or a vertex are visited for every
 * triangle they touch (inclusive edges).
 */
function forEachCoveredPoint(grid, positions, indices, stride, visit) {
  const { width, height, heights, cellSize = 1, heightScale = 1 } = grid;
  if (heights.length !== width * height) {
    throw new Error(
      `mesh error: expected ${width * height} heights for a ${width}x${height} grid, got ${heights.length}`,
    );
  }
  const inv = 1 / cellSize;
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const i0 = indices[t] * stride,
      i1 = indices[t + 1] * stride,
      i2 = indices[t + 2] * stride;
    // Work in grid units so that grid point (col, row) is simply (col, row).
    const x0 = positions[i0] * inv,
      y0 = positions[i0 + 1] * inv,
      z0 = positions[i0 + 2];
    const x1 = positions[i1] * inv,
      y1 = positions[i1 + 1] * inv,
      z1 = positions[i1 + 2];
    const x2 = positions[i2] * inv,
      y2 = positions[i2 + 1] * inv,
      z2 = positions[i2 + 2];
    const area2 = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (Math.abs(area2) < 1e-12) continue; // a degenerate triangle covers no area
    const invArea = 1 / area2; // its sign makes the weights positive for either orientation

    const colMin = Math.max(0, Math.ceil(Math.min(x0, x1, x2) - INSIDE_EPS));
    const colMax = Math.min(width - 1, Math.floor(Math.max(x0, x1, x2) + INSIDE_EPS));
    const rowMin = Math.max(0, Math.ceil(Math.min(y0, y1, y2) - INSIDE_EPS));
    const rowMax = Math.min(height - 1, Math.floor(Math.max(y0, y1, y2) + INSIDE_EPS));

    for (let row = rowMin; row <= rowMax; row++) {
      for (let col = colMin; col <= colMax; col++) {
        const w0 = ((x1 - col) * (y2 - row) - (y1 - row) * (x2 - col)) * invArea;
        if (w0 < -INSIDE_EPS) continue;
        const w1 = ((x2 - col) * (y0 - row) - (y2 - row) * (x0 - col)) * invArea;
        if (w1 < -INSIDE_EPS) continue;
        const w2 = 1 - w0 - w1;
        if (w2 < -INSIDE_EPS) continue;
        const p = row * width + col;
        visit(t / 3, p, Math.abs(heights[p] * heightScale - (w0 * z0 + w1 * z1 + w2 * z2)));
      }
    }
  }
}

/**
 * Statistics of |z_input - z_mesh| over the grid points.
 * grid: { width, height, heights (row-major), cellSize = 1, heightScale = 1 } - the same layout and
 * scale as lib/terrain.js gridMesh. positions: x, y, z per vertex (stride 3 unless given).
 * Returns { max, mean, rms, uncovered, maxAt: { row, col } | null }; max, mean and rms are over
 * the covered points, uncovered counts grid points no triangle contains (a mesh that lost part of
 * the domain, e.g. a cut-off corner).
 */
export function verticalErrorStats(grid, positions, indices, { stride = 3 } = {}) {
  const { width } = grid;
  // Per grid point: the largest error any covering triangle gives it, -1 while uncovered.
  const error = new Float64Array(grid.width * grid.height).fill(-1);
  forEachCoveredPoint(grid, positions, indices, stride, (t, p, e) => {
    if (e > error[p]) error[p] = e;
  });

  let max = 0,
    sum = 0,
    sumSq = 0,
    covered = 0,
    maxAt = null;
  for (let p = 0; p < error.length; p++) {
    const e = error[p];
    if (e < 0) continue;
    covered++;
    sum += e;
    sumSq += e * e;
    if (e > max || maxAt === null) {
      max = e;
      maxAt = { row: Math.floor(p / width), col: p % width };
    }
  }
  return {
    max,
    mean: covered ? sum / covered : 0,
    rms: covered ? Math.sqrt(sumSq / covered) : 0,
    uncovered: error.length - covered,
    maxAt,
  };
}

/**
 * Each triangle's own vertical error: the largest |z_input - z_triangle| over the grid points it
 * covers (a Float64Array, one per triangle).
 */
export function triangleVerticalErrors(grid, positions, indices, { stride = 3 } = {}) {
  const errors = new Float64Array(indices.length / 3);
  forEachCoveredPoint(grid, positions, indices, stride, (t, p, e) => {
    if (e > errors[t]) errors[t] = e;
  });
  return errors;
}

/**
 * The largest |z_input - z_mesh(x, y)| over all grid points, or Infinity when some grid point is
 * not covered by the mesh (its error is undefined; use verticalErrorStats to see how many).
 */
export function maxVerticalError(grid, positions, indices, options) {
  const stats = verticalErrorStats(grid, positions, indices, options);
  return stats.uncovered > 0 ? Infinity : stats.max;
}
