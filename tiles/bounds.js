// Bounding volumes of a tile (3D Tiles 1.1): a `region` (radians and heights) when the tileset is
// georeferenced, else an axis-aligned `box` in the local frame; both hold the skirts.

import { ecef } from './frame.js';

export function tileBounds(tile, frame, width, skirtDepth) {
  let hMin = Infinity,
    hMax = -Infinity;
  for (const h of tile.heights) {
    if (h < hMin) hMin = h;
    if (h > hMax) hMax = h;
  }
  hMin -= skirtDepth;
  const { col0, col1, row0, row1 } = tile.window;
  if (frame.georeferenced) {
    // Edges of a UTM grid are not meridians: take the extremes over the window's border samples.
    let west = Infinity,
      east = -Infinity,
      south = Infinity,
      north = -Infinity;
    const visit = (c, r) => {
      const [lon, lat] = frame.lonLat(c, r);
      west = Math.min(west, lon);
      east = Math.max(east, lon);
      south = Math.min(south, lat);
      north = Math.max(north, lat);
    };
    const steps = 16;
    for (let i = 0; i <= steps; i++) {
      const c = col0 + ((col1 - col0) * i) / steps,
        r = row0 + ((row1 - row0) * i) / steps;
      (visit(c, row0), visit(c, row1), visit(col0, r), visit(col1, r));
    }
    const rad = Math.PI / 180;
    const margin = 1e-9; // radians: rounding of the corners
    return {
      region: [west * rad - margin, south * rad - margin, east * rad + margin, north * rad + margin, hMin, hMax],
    };
  }
  const a = frame.position(col0, row1, hMin);
  const b = frame.position(col1, row0, hMax);
  const centre = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];
  const half = [Math.abs(b[0] - a[0]) / 2, Math.abs(b[1] - a[1]) / 2, Math.max(Math.abs(b[2] - a[2]) / 2, 1e-3)];
  return { box: [...centre, half[0], 0, 0, 0, half[1], 0, 0, 0, half[2]] };
}

/** The tile's centre in the frame (the GLB node's translation). */
export function tileCentre(tile, frame, width) {
  const { col0, col1, row0, row1 } = tile.window;
  let h = 0;
  for (const v of tile.heights) h += v;
  h /= tile.heights.length || 1;
  return frame.position((col0 + col1) / 2, (row0 + row1) / 2, Math.round(h));
}

/**
 * The largest distance between two corners of a bounding volume (metres): what a tile's content can
 * deviate from nothing at all, so the error of not drawing it (a tileset's top-level geometricError).
 */
export function volumeSize({ region, box }) {
  if (box) {
    const axes = [0, 1, 2].map((k) => Math.hypot(box[3 + 3 * k], box[4 + 3 * k], box[5 + 3 * k]));
    return 2 * Math.hypot(...axes);
  }
  const [west, south, east, north, low, high] = region;
  const deg = 180 / Math.PI;
  const corners = [];
  for (const lon of [west, east])
    for (const lat of [south, north]) for (const h of [low, high]) corners.push(ecef(lon * deg, lat * deg, h));
  let most = high - low;
  for (const a of corners)
    for (const b of corners) most = Math.max(most, Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  return most;
}
