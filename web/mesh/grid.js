// Grid meshes for height fields: one vertex per sample, two triangles per cell.
// x grows with the column, y with the row *upwards* (row 0 of an image is its top edge, so it gets the
// largest y); z is the height. The result is a planar triangulation of a rectangle, which is exactly
// what the library wants as input.

/**
 * @param {Float32Array|Float64Array} heights  width*height samples, row-major, row 0 = top
 * @param {number} width
 * @param {number} height
 * @param {number} cell  spacing between samples in x and y (same unit as the heights)
 * @returns {{positions: Float32Array, indices: Uint32Array}}
 */
export function gridMesh(heights, width, height, cell = 1) {
  if (width < 2 || height < 2) throw new Error(`a height field needs at least 2x2 samples, got ${width}x${height}`);
  const n = width * height;
  const positions = new Float32Array(n * 3);
  for (let row = 0; row < height; row++) {
    for (let col = 0; col < width; col++) {
      const v = row * width + col;
      positions[3 * v] = col * cell;
      positions[3 * v + 1] = (height - 1 - row) * cell;
      positions[3 * v + 2] = heights[v];
    }
  }
  const indices = new Uint32Array((width - 1) * (height - 1) * 6);
  let t = 0;
  for (let row = 0; row < height - 1; row++) {
    for (let col = 0; col < width - 1; col++) {
      const a = row * width + col; // top-left
      const b = a + 1; // top-right
      const c = a + width; // bottom-left
      const d = c + 1; // bottom-right
      // Alternate the diagonal like a chequerboard so the grid has no preferred direction (a
      // single diagonal makes long straight ridges look stair-cased at coarse levels).
      // Row index grows downwards in y, so (a, c, b) is counter-clockwise in the x,y plane.
      if ((row + col) & 1) {
        indices.set([a, c, d, a, d, b], t);
      } else {
        indices.set([a, c, b, b, c, d], t);
      }
      t += 6;
    }
  }
  return { positions, indices };
}
