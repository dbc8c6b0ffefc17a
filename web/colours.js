// Vertex colours by height: a hypsometric ramp (lowland green, forest, rock, snow), chosen so relief
// reads at a glance even with flat shading.
import { Color } from 'three';

const RAMP = [
  [0.0, new Color(0x3a6a42)],
  [0.25, new Color(0x5f7f3f)],
  [0.5, new Color(0x8a7450)],
  [0.72, new Color(0x7d746c)],
  [0.88, new Color(0xb9b4ae)],
  [1.0, new Color(0xf4f6f8)],
];

export function heightColours(positions, zMin, zMax, out) {
  const range = zMax - zMin || 1;
  const c = new Color();
  for (let i = 0; i < positions.length; i += 3) {
    const t = Math.min(Math.max((positions[i + 2] - zMin) / range, 0), 1);
    let k = 1;
    while (k < RAMP.length - 1 && RAMP[k][0] < t) k++;
    const [t0, c0] = RAMP[k - 1],
      [t1, c1] = RAMP[k];
    c.copy(c0).lerp(c1, (t - t0) / (t1 - t0)); // colours are linear here (three converts hex on input)
    out[i] = c.r;
    out[i + 1] = c.g;
    out[i + 2] = c.b;
  }
}

export function uniformColours(out) {
  const c = new Color(0xb8bec8);
  for (let i = 0; i < out.length; i += 3) {
    out[i] = c.r;
    out[i + 1] = c.g;
    out[i + 2] = c.b;
  }
}
