// The app's input: a 33 x 33 height grid (x, y in the plane, z a height) as two triangles per
// cell. Deterministic, so the Node side of the test builds the very same mesh.
export function heightGrid(side = 33) {
  const positions = new Float32Array(side * side * 3);
  for (let row = 0; row < side; row++) {
    for (let col = 0; col < side; col++) {
      const i = 3 * (row * side + col);
      positions[i] = col;
      positions[i + 1] = row;
      positions[i + 2] = 4 * Math.sin(col / 5) * Math.cos(row / 7) + 0.05 * ((col * 7 + row * 13) % 11);
    }
  }
  const indices = new Uint32Array((side - 1) * (side - 1) * 6);
  let t = 0;
  for (let row = 0; row + 1 < side; row++) {
    for (let col = 0; col + 1 < side; col++) {
      const a = row * side + col,
        b = a + 1,
        c = a + side,
        d = c + 1;
      indices.set([a, b, d, a, d, c], t);
      t += 6;
    }
  }
  return { positions, indices };
}
