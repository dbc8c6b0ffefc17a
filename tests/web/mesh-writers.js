// Small height-field meshes written as ASCII STL and PLY for the browser test (so those loaders get
// exercised without committing more fixtures). A side x side grid, z up, a smooth bump.

function grid(side) {
  const v = [];
  for (let j = 0; j < side; j++) {
    for (let i = 0; i < side; i++) {
      const u = i / (side - 1),
        w = j / (side - 1);
      v.push([u * 10, w * 10, 3 * Math.exp(-((u - 0.5) ** 2 + (w - 0.5) ** 2) / 0.08)]);
    }
  }
  const f = [];
  for (let j = 0; j < side - 1; j++) {
    for (let i = 0; i < side - 1; i++) {
      const a = j * side + i,
        b = a + 1,
        c = a + side,
        d = c + 1;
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
  return (
    [
      'ply',
      'format ascii 1.0',
      `element vertex ${v.length}`,
      'property float x',
      'property float y',
      'property float z',
      `element face ${f.length}`,
      'property list uchar int vertex_indices',
      'end_header',
      ...v.map((p) => p.map((x) => x.toFixed(5)).join(' ')),
      ...f.map((t) => `3 ${t.join(' ')}`),
    ].join('\n') + '\n'
  );
}

/**
 * A closed sphere as OBJ text (an octahedron subdivided `depth` times, pushed onto the unit
 * sphere): no height field along any axis, so the page builds it in surface mode.
 * Returns { text, vertices }.
 */
export function sphereObj(depth = 3) {
  const v = [
    [1, 0, 0],
    [-1, 0, 0],
    [0, 1, 0],
    [0, -1, 0],
    [0, 0, 1],
    [0, 0, -1],
  ];
  let f = [
    [0, 2, 4],
    [2, 1, 4],
    [1, 3, 4],
    [3, 0, 4],
    [2, 0, 5],
    [1, 2, 5],
    [3, 1, 5],
    [0, 3, 5],
  ];
  const unit = (p) => {
    const l = Math.hypot(...p);
    return p.map((x) => x / l);
  };
  for (let d = 0; d < depth; d++) {
    const mid = new Map();
    const m = (a, b) => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      if (!mid.has(key)) {
        v.push(unit(v[a].map((x, k) => (x + v[b][k]) / 2)));
        mid.set(key, v.length - 1);
      }
      return mid.get(key);
    };
    f = f.flatMap(([a, b, c]) => {
      const ab = m(a, b),
        bc = m(b, c),
        ca = m(c, a);
      return [
        [a, ab, ca],
        [ab, b, bc],
        [ca, bc, c],
        [ab, bc, ca],
      ];
    });
  }
  const lines = [
    '# a subdivided octahedron on the unit sphere',
    ...v.map((p) => `v ${p.map((x) => x.toFixed(6)).join(' ')}`),
    ...f.map((t) => `f ${t.map((k) => k + 1).join(' ')}`),
  ];
  return { text: lines.join('\n') + '\n', vertices: v.length };
}

/**
 * A unit sphere with UVs, its vertices split along UV seams as exporters write them. 'cube': six
 * n x n grids of a cube pushed onto the sphere, each face its own chart in a 3 x 2 texture atlas
 * (seams between charts only). 'latlong': one latitude-longitude chart, `n` rows and 2n columns,
 * cut open along a meridian, so that the chart meets itself along that seam (and the poles are
 * fans of split vertices). Returns { positions, uvs, indices }.
 */
export function uvSphere(layout, n = 8) {
  const positions = [],
    uvs = [],
    indices = [];
  const unit = (p) => {
    const l = Math.hypot(...p);
    return p.map((x) => x / l);
  };
  if (layout === 'cube') {
    // Face k: axis k % 3, sign +/-; (s, t) over [-1, 1]^2 on the two other axes, counter-clockwise from outside.
    for (let k = 0; k < 6; k++) {
      const axis = k % 3,
        sign = k < 3 ? 1 : -1,
        base = positions.length / 3;
      for (let j = 0; j <= n; j++) {
        for (let i = 0; i <= n; i++) {
          const s = -1 + (2 * i) / n,
            t = -1 + (2 * j) / n,
            p = [0, 0, 0];
          p[axis] = sign;
          p[(axis + 1) % 3] = sign * s;
          p[(axis + 2) % 3] = t;
          positions.push(...unit(p));
          uvs.push(((k % 3) + i / n) / 3, (Math.floor(k / 3) + j / n) / 2);
        }
      }
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const a = base + j * (n + 1) + i,
            b = a + 1,
            c = a + n + 1,
            d = c + 1;
          indices.push(a, b, d, a, d, c);
        }
      }
    }
  } else {
    const rows = n,
      columns = 2 * n;
    for (let j = 0; j <= rows; j++) {
      for (let i = 0; i <= columns; i++) {
        // The seam's two columns and each pole's row get exactly equal positions (sin(2 pi) is not 0).
        const theta = (j / rows) * Math.PI,
          phi = ((i % columns) / columns) * 2 * Math.PI;
        const r = j === 0 || j === rows ? 0 : Math.sin(theta);
        positions.push(r * Math.cos(phi), j === 0 ? 1 : j === rows ? -1 : Math.cos(theta), -r * Math.sin(phi));
        uvs.push(i / columns, j / rows);
      }
    }
    const id = (i, j) => j * (columns + 1) + i;
    for (let j = 0; j < rows; j++) {
      for (let i = 0; i < columns; i++) {
        const a = id(i, j),
          b = id(i + 1, j),
          c = id(i, j + 1),
          d = id(i + 1, j + 1);
        if (j > 0) indices.push(a, c, b); // the pole rows are fans: their other triangle has no area
        if (j < rows - 1) indices.push(b, c, d);
      }
    }
  }
  return { positions: Float32Array.from(positions), uvs: Float32Array.from(uvs), indices: Uint32Array.from(indices) };
}

/**
 * A textured GLB of `mesh` ({ positions, uvs, indices }, e.g. uvSphere()): one primitive with
 * TEXCOORD_0 and a base-colour texture, the PNG bytes `png` embedded. Returns a Buffer.
 */
export function texturedGlb({ positions: p, uvs: t, indices: ix }, png) {
  const pad = (n) => (n + 3) & ~3;
  const views = [p, t, ix].map((a) => Buffer.from(a.buffer, a.byteOffset, a.byteLength)).concat([Buffer.from(png)]);
  const offsets = [];
  let length = 0;
  for (const b of views) {
    offsets.push(length);
    length = pad(length + b.length);
  }
  const bin = Buffer.alloc(length);
  views.forEach((b, k) => b.copy(bin, offsets[k]));
  const json = {
    asset: { version: '2.0', generator: 'restricted-lod tests' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name: 'globe' }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, TEXCOORD_0: 1 }, indices: 2, material: 0 }] }],
    materials: [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 }, metallicFactor: 0 } }],
    textures: [{ source: 0, sampler: 0 }],
    samplers: [{ magFilter: 9728, minFilter: 9728 }],
    images: [{ bufferView: 3, mimeType: 'image/png' }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: p.length / 3, type: 'VEC3', min: [-1, -1, -1], max: [1, 1, 1] },
      { bufferView: 1, componentType: 5126, count: t.length / 2, type: 'VEC2' },
      { bufferView: 2, componentType: 5125, count: ix.length, type: 'SCALAR' },
    ],
    bufferViews: views.map((b, k) => ({ buffer: 0, byteOffset: offsets[k], byteLength: b.length })),
    buffers: [{ byteLength: bin.length }],
  };
  let text = Buffer.from(JSON.stringify(json));
  text = Buffer.concat([text, Buffer.alloc(pad(text.length) - text.length, 0x20)]);
  const chunk = (type, body) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(body.length, 0);
    h.write(type, 4);
    return Buffer.concat([h, body]);
  };
  const header = Buffer.alloc(12);
  header.write('glTF', 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + text.length + 8 + bin.length, 8);
  return Buffer.concat([header, chunk('JSON', text), chunk('BIN\0', bin)]);
}
