import { PNG } from 'pngjs';

/**
 * Decodes a PNG (a screenshot) to 8-bit RGBA pixels with pngjs, so a test can check that a
 * screenshot is not blank. `channels` is always 4: RGB files come back with alpha 255.
 */
export function decodePng(png: Buffer): {
  width: number;
  height: number;
  channels: number;
  pixels: Uint8Array;
} {
  const { width, height, data } = PNG.sync.read(png);
  return { width, height, channels: 4, pixels: data };
}

/** Number of distinct colours (quantised to 4 bits a channel) and the luminance standard deviation. */
export function imageVariety(png: Buffer): { distinctColours: number; lumaStdDev: number } {
  const { channels, pixels } = decodePng(png);
  const colours = new Set<number>();
  let sum = 0;
  let sumSq = 0;
  const n = pixels.length / channels;
  for (let i = 0; i < pixels.length; i += channels) {
    const r = pixels[i];
    const g = pixels[i + 1];
    const b = pixels[i + 2];
    colours.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
    const luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    sum += luma;
    sumSq += luma * luma;
  }
  const mean = sum / n;
  return { distinctColours: colours.size, lumaStdDev: Math.sqrt(Math.max(0, sumSq / n - mean * mean)) };
}
