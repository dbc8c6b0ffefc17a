// Height fields from images, decoded in the worker. Two kinds are understood:
//  - Mapbox terrain-RGB: height = -10000 + (R*65536 + G*256 + B) * 0.1 metres (lib/terrain.js);
//  - grey-scale heightmaps (every pixel has R = G = B): height = grey level, scaled (see below).
// An image is grey-scale when no pixel has differing channels; anything else is read as terrain-RGB.

/** RGBA bytes of an image file, decoded without colour management (terrain-RGB needs exact bytes). */
export async function decodeImage(blob) {
  const bitmap = await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  ctx.drawImage(bitmap, 0, 0);
  bitmap.close();
  const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
  return { rgba: data, width: canvas.width, height: canvas.height };
}

export function isGreyscale(rgba) {
  for (let i = 0; i < rgba.length; i += 4) {
    if (rgba[i] !== rgba[i + 1] || rgba[i] !== rgba[i + 2]) return false;
  }
  return true;
}

/**
 * Grey levels 0..255 mapped to 0..relief, where relief is a quarter of the image's larger side (in
 * cell units): a grey-scale image carries no scale, and this gives hills you can see without
 * looking like needles.
 */
export function greyscaleHeights(rgba, width, height) {
  const relief = Math.max(width, height) * 0.25;
  const out = new Float32Array(width * height);
  for (let i = 0; i < out.length; i++) out[i] = (rgba[4 * i] / 255) * relief;
  return out;
}
