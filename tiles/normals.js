// Vertex normals of a tile in the tileset's frame from the DEM's slopes (tiles/vertex-slopes.js):
// the cross product of the surface's tangents along the DEM's columns and rows, each taken through
// tiles/frame.js so that it bends with the ellipsoid in ECEF. Only the vertex's sample, height and
// slope go in, so every tile holding a vertex gives it the same normal.

/** The unit normal at sample (col, row) of height h and slope [gc, gr], pointing up (away from the Earth's centre in ECEF). */
export function slopeNormal(frame, col, row, h, gc, gr) {
  const e1 = frame.position(col + 1, row, h + gc),
    e0 = frame.position(col - 1, row, h - gc);
  const n1 = frame.position(col, row - 1, h - gr),
    n0 = frame.position(col, row + 1, h + gr); // rows grow south
  const ex = e1[0] - e0[0],
    ey = e1[1] - e0[1],
    ez = e1[2] - e0[2];
  const nx = n1[0] - n0[0],
    ny = n1[1] - n0[1],
    nz = n1[2] - n0[2];
  let x = ey * nz - ez * ny,
    y = ez * nx - ex * nz,
    z = ex * ny - ey * nx;
  const p = frame.position(col, row, h);
  // east x north is up on a north-up grid; a grid stored south-up flips it
  if (frame.georeferenced ? x * p[0] + y * p[1] + z * p[2] < 0 : z < 0) ((x = -x), (y = -y), (z = -z));
  const l = Math.hypot(x, y, z) || 1;
  return [x / l, y / l, z / l];
}

/** Unit normals (3 per vertex, float64) of a tile's vertices; width: the DEM's. */
export function tileNormals(tile, frame, width) {
  const n = tile.samples.length;
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const s = tile.samples[i];
    const col = s % width,
      row = (s - col) / width;
    out.set(slopeNormal(frame, col, row, tile.heights[i], tile.slopes[2 * i], tile.slopes[2 * i + 1]), 3 * i);
  }
  return out;
}
