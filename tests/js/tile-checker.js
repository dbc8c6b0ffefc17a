// An independent checker of terrain tiles (docs/tiles.md "Guarantees"), written from the contract
// alone: it reads the DEM itself and uses none of the code under test. For one tile it checks that
//   - every vertex is a sample of the tile's window and the four corners are vertices;
//   - the triangles tile the window's rectangle: each strictly counter-clockwise on the integer grid
//     (x = column, y = -row, exact in doubles), each edge in at most two triangles (opposite ways),
//     edges in one triangle on the window's border, doubled areas adding up to the rectangle's;
//   - edges.west/south/east/north list exactly the vertices on each side, in order;
//   - heights are the DEM's at valid samples;
//   - geometricError is at least the exact max |height - surface| over every valid sample of the
//     window (each sample found by a bounding-box scan with exact inside tests), and not far above.
// neighbours(tiles) then checks that tiles of a level agree on their shared edges.

export function tileWindow(info, level, x, y) {
  const span = info.tileSize * 2 ** (info.finestLevel - level);
  return {
    col0: x * span,
    row0: y * span,
    col1: Math.min((x + 1) * span, info.width - 1),
    row1: Math.min((y + 1) * span, info.height - 1),
  };
}

const orient = (ax, ay, bx, by, cx, cy) => (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);

export function checkTile(tile, dem, info) {
  const problems = [];
  const fail = (m) => problems.push(`tile ${tile.level}/${tile.x}/${tile.y}: ${m}`);
  const { width } = dem;
  const win = tileWindow(info, tile.level, tile.x, tile.y);
  const valid = (v) => v === v && v !== dem.noData;
  const n = tile.samples.length;
  const col = new Float64Array(n),
    row = new Float64Array(n),
    z = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const s = tile.samples[i];
    col[i] = s % width;
    row[i] = Math.floor(s / width);
    if (col[i] < win.col0 || col[i] > win.col1 || row[i] < win.row0 || row[i] > win.row1)
      fail(`vertex ${i} (sample ${s}) is outside the window`);
    const h = dem.heights[s];
    if (valid(h)) {
      if (Math.fround(h) !== tile.heights[i]) fail(`vertex ${i}: height ${tile.heights[i]} is not the DEM's ${h}`);
      z[i] = h;
    } else z[i] = tile.heights[i];
  }
  const ids = new Set(tile.samples);
  for (const [c, r] of [
    [win.col0, win.row0],
    [win.col1, win.row0],
    [win.col0, win.row1],
    [win.col1, win.row1],
  ])
    if (!ids.has(r * width + c)) fail(`corner (${c}, ${r}) is not a vertex`);

  const edges = new Map();
  let area2 = 0;
  const X = (v) => col[v];
  const Y = (v) => -row[v];
  for (let t = 0; t < tile.indices.length; t += 3) {
    const [a, b, c] = [tile.indices[t], tile.indices[t + 1], tile.indices[t + 2]];
    if (!(a < n && b < n && c < n)) {
      fail(`triangle ${t / 3} names a vertex out of range`);
      continue;
    }
    const o = orient(X(a), Y(a), X(b), Y(b), X(c), Y(c));
    if (!(o > 0)) fail(`triangle ${t / 3} is not strictly counter-clockwise (${o})`);
    area2 += o;
    for (const [p, q] of [
      [a, b],
      [b, c],
      [c, a],
    ]) {
      const k = `${p},${q}`;
      if (edges.has(k)) fail(`edge ${k} is in two triangles the same way`);
      edges.set(k, true);
    }
  }
  const w = win.col1 - win.col0,
    h = win.row1 - win.row0;
  if (area2 !== 2 * w * h) fail(`triangles cover ${area2 / 2} cells, the window has ${w * h}`);
  const onSameSide = (p, q) =>
    (col[p] === win.col0 && col[q] === win.col0) ||
    (col[p] === win.col1 && col[q] === win.col1) ||
    (row[p] === win.row0 && row[q] === win.row0) ||
    (row[p] === win.row1 && row[q] === win.row1);
  let borderLength = 0;
  for (const k of edges.keys()) {
    const [p, q] = k.split(',').map(Number);
    if (edges.has(`${q},${p}`)) continue;
    if (!onSameSide(p, q)) fail(`edge ${p}-${q} is in one triangle but not on the border`);
    borderLength += Math.abs(col[p] - col[q]) + Math.abs(row[p] - row[q]);
  }
  if (borderLength !== 2 * (w + h)) fail(`border edges run ${borderLength}, the window's perimeter is ${2 * (w + h)}`);

  const sides = {
    west: (i) => col[i] === win.col0,
    east: (i) => col[i] === win.col1,
    north: (i) => row[i] === win.row0,
    south: (i) => row[i] === win.row1,
  };
  for (const [side, on] of Object.entries(sides)) {
    const expected = [];
    for (let i = 0; i < n; i++) if (on(i)) expected.push(i);
    expected.sort((p, q) => tile.samples[p] - tile.samples[q]);
    const got = Array.from(tile.edges[side]);
    if (expected.join() !== got.join())
      fail(`edges.${side} is [${got.slice(0, 8)}...], the vertices on that side are [${expected.slice(0, 8)}...]`);
  }

  // The exact error: every valid sample against the triangle that holds it.
  let exact = 0;
  for (let t = 0; t < tile.indices.length; t += 3) {
    const [a, b, c] = [tile.indices[t], tile.indices[t + 1], tile.indices[t + 2]];
    const c0 = Math.min(col[a], col[b], col[c]),
      c1 = Math.max(col[a], col[b], col[c]);
    const r0 = Math.min(row[a], row[b], row[c]),
      r1 = Math.max(row[a], row[b], row[c]);
    const area = orient(X(a), Y(a), X(b), Y(b), X(c), Y(c));
    for (let r = r0; r <= r1; r++)
      for (let cc = c0; cc <= c1; cc++) {
        const px = cc,
          py = -r;
        const wa = orient(X(b), Y(b), X(c), Y(c), px, py);
        const wb = orient(X(c), Y(c), X(a), Y(a), px, py);
        const wc = orient(X(a), Y(a), X(b), Y(b), px, py);
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const v = dem.heights[r * width + cc];
        if (!valid(v)) continue;
        const surface = (wa * z[a] + wb * z[b] + wc * z[c]) / area;
        const d = Math.abs(v - surface);
        if (d > exact) exact = d;
      }
  }
  if (!(tile.geometricError >= exact * (1 - 1e-12) - 1e-12))
    fail(`geometricError ${tile.geometricError} is below the exact error ${exact}`);
  if (tile.geometricError > exact * (1 + 1e-5) + 1e-6)
    fail(`geometricError ${tile.geometricError} is well above the exact error ${exact}`);
  const budget = info.maxError * 2 ** (info.finestLevel - tile.level);
  if (exact > budget * (1 + 1e-9)) fail(`exact error ${exact} is over the level's budget ${budget}`);
  return { problems, exact };
}

/** Tiles of a level that meet along an edge list the same samples with the same heights. */
export function checkNeighbours(tiles) {
  const problems = [];
  const byKey = new Map(tiles.map((t) => [`${t.level}/${t.x}/${t.y}`, t]));
  const along = (t, side) => Array.from(t.edges[side], (i) => `${t.samples[i]}:${t.heights[i]}`).join();
  for (const t of tiles) {
    const east = byKey.get(`${t.level}/${t.x + 1}/${t.y}`);
    if (east && along(t, 'east') !== along(east, 'west'))
      problems.push(`tiles ${t.level}/${t.x}/${t.y} and its east neighbour differ along their edge`);
    const south = byKey.get(`${t.level}/${t.x}/${t.y + 1}`);
    if (south && along(t, 'south') !== along(south, 'north'))
      problems.push(`tiles ${t.level}/${t.x}/${t.y} and its south neighbour differ along their edge`);
  }
  return problems;
}
