// Regenerates the small demo fixtures under fixtures/ (run: node tests/web/make-fixtures.mjs).
// They are committed; this script documents how they were made.
//   fixtures/web-terrain.obj    49x49 grid terrain, *y-up* (exercises the page's up-axis detection)
//   fixtures/web-heightmap.png  129x129 8-bit grey-scale heightmap
//   fixtures/web-spot.obj       Spot the cow (closed, genus 0: not a height field), copied by hand
//                               from the shared test data (Keenan Crane's model, see its SOURCES.md)
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';

const fixtures = new URL('../../fixtures/', import.meta.url);

function hill(u, v) {
  return (
    Math.exp(-((u - 0.4) ** 2 + (v - 0.55) ** 2) / 0.05) +
    0.35 * Math.exp(-((u - 0.75) ** 2 + (v - 0.25) ** 2) / 0.02) +
    0.05 * Math.sin(12 * u) * Math.cos(9 * v)
  );
}

function terrainObj(side = 49) {
  const lines = ['# 49x49 synthetic terrain, y is up (x, z horizontal)', 'o terrain'];
  for (let j = 0; j < side; j++) {
    for (let i = 0; i < side; i++) {
      const u = i / (side - 1),
        v = j / (side - 1);
      lines.push(`v ${(u * 100).toFixed(3)} ${(hill(u, v) * 20).toFixed(3)} ${(v * 100).toFixed(3)}`);
    }
  }
  const id = (i, j) => j * side + i + 1; // OBJ is 1-based
  for (let j = 0; j < side - 1; j++) {
    for (let i = 0; i < side - 1; i++) {
      lines.push(
        `f ${id(i, j)} ${id(i, j + 1)} ${id(i + 1, j)}`,
        `f ${id(i + 1, j)} ${id(i, j + 1)} ${id(i + 1, j + 1)}`,
      );
    }
  }
  return lines.join('\n') + '\n';
}

function heightmapPng(side = 129) {
  const png = new PNG({ width: side, height: side, colorType: 0, inputColorType: 6, bitDepth: 8 });
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x++) {
      const g = Math.round(Math.min(Math.max(hill(x / (side - 1), y / (side - 1)) / 1.1, 0), 1) * 255);
      const k = 4 * (y * side + x);
      png.data[k] = png.data[k + 1] = png.data[k + 2] = g;
      png.data[k + 3] = 255;
    }
  }
  return PNG.sync.write(png, { colorType: 0, inputColorType: 6 });
}

writeFileSync(new URL('web-terrain.obj', fixtures), terrainObj());
writeFileSync(new URL('web-heightmap.png', fixtures), heightmapPng());
console.log('wrote fixtures/web-terrain.obj and fixtures/web-heightmap.png');
