// Small height-field meshes written as ASCII STL and PLY for the browser test (so those loaders get
// exercised without committing more fixtures). A side x side grid, z up, a smooth bump.

function grid(side) {
  const v = [];
  for (let j = 0; j < side; j++) {
    for (let i = 0; i < side; i++) {
      const u = i / (side - 1), w = j / (side - 1);
      v.push([u * 10, w * 10, 3 * Math.exp(-((u - 0.5) ** 2 + (w - 0.5) ** 2) / 0.08)]);
    }
  }
  const f = [];
  for (let j = 0; j < side - 1; j++) {
    for (let i = 0; i < side - 1; i++) {
      const a = j * side + i, b = a + 1, c = a + side, d = c + 1;
      f.push([a, b, d], [a, d, c]);
    }
  }
  return { v, f };
}

/** ASCII STL: a triangle soup (every corner repeated), so the page must weld it. */
export function stlText(side) {
  const { v, f } = grid(side);
  const out = ['solid bump'];
  for (const t of f) {
    out.push('  facet normal 0 0 1', '    outer loop');
    for (const k of t) out.push(`      vertex ${v[k].map((x) => x.toFixed(5)).join(' ')}`);
    out.push('    endloop', '  endfacet');
  }
  out.push('endsolid bump');
  return out.join('\n') + '\n';
}

export function plyText(side) {
  const { v, f } = grid(side);
  return [
    'ply', 'format ascii 1.0', `element vertex ${v.length}`, 'property float x', 'property float y', 'property float z',
    `element face ${f.length}`, 'property list uchar int vertex_indices', 'end_header',
    ...v.map((p) => p.map((x) => x.toFixed(5)).join(' ')),
    ...f.map((t) => `3 ${t.join(' ')}`),
  ].join('\n') + '\n';
}
