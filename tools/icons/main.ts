import { mkdirSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';

/**
 * Draws the app icons procedurally (no art files): a wooden ball resting on a plank above
 * water, in the favicon's colours, on the game's night-blue background. Writes public/icons/.
 * Run: npx tsx tools/icons/main.ts
 */
type Rgb = [number, number, number];
const BACKGROUND: Rgb = [11, 19, 32];
const GLOW: Rgb = [255, 213, 138];
const WOOD: Rgb = [156, 107, 56];
const PLANK: Rgb = [112, 78, 44];
const WATER: Rgb = [59, 127, 209];

const mix = (a: Rgb, b: Rgb, t: number): Rgb => [0, 1, 2].map((i) => a[i] + (b[i] - a[i]) * t) as Rgb;
const clamp01 = (v: number) => Math.min(1, Math.max(0, v));
/** Anti-aliased coverage of a signed distance (negative inside), one pixel wide. */
const cover = (distance: number, pixel: number) => clamp01(0.5 - distance / pixel);

/** The colour at (u, v) in [0, 1]², `scale` shrinks the drawing toward the centre (maskable safe zone). */
function shade(u: number, v: number, scale: number, pixel: number): Rgb {
  const x = (u - 0.5) / scale;
  const y = (v - 0.5) / scale;
  const p = pixel / scale;
  // Sky: a warm glow behind the ball fading into the background.
  let colour = mix(BACKGROUND, GLOW, 0.35 * clamp01(1 - Math.hypot(x, y + 0.05) / 0.6));
  // Water band at the bottom, with a lighter line at its surface.
  const waterTop = 0.3;
  colour = mix(colour, WATER, 0.85 * cover(waterTop - y, p));
  colour = mix(colour, [150, 200, 255], cover(Math.abs(y - waterTop) - 0.008, p));
  // Plank under the ball.
  const plank = Math.max(Math.abs(x) - 0.36, Math.abs(y - 0.19) - 0.035);
  colour = mix(colour, PLANK, cover(plank, p));
  // The ball: lit from the upper left, a grain of rings, a highlight.
  const bx = x;
  const by = y + 0.045; // resting on the plank
  const r = 0.2;
  const d = Math.hypot(bx, by) - r;
  if (d < p) {
    const nz = Math.sqrt(Math.max(0, r * r - bx * bx - by * by)) / r;
    const light = clamp01(0.35 + 0.65 * (-0.45 * (bx / r) - 0.55 * (by / r) + 0.7 * nz));
    const grain = 0.9 + 0.1 * Math.sin(Math.hypot(bx + 0.07, by + 0.05) * 90);
    let ball = mix([40, 24, 12], WOOD, light * grain);
    const highlight = clamp01(1 - Math.hypot(bx + 0.07, by + 0.08) / 0.05);
    ball = mix(ball, [255, 240, 215], highlight * highlight * 0.8);
    colour = mix(colour, ball, cover(d, p));
  }
  return colour;
}

function icon(size: number, scale: number): Buffer {
  const png = new PNG({ width: size, height: size });
  for (let py = 0; py < size; py++)
    for (let px = 0; px < size; px++) {
      const c = shade((px + 0.5) / size, (py + 0.5) / size, scale, 1 / size);
      png.data.set([...c.map((v) => Math.round(v)), 255], (py * size + px) * 4);
    }
  // RGBA, no row filter, zlib's default strategy at level 9: the bytes the icons were first written with.
  return PNG.sync.write(png, { colorType: 6, filterType: 0, deflateLevel: 9, deflateStrategy: 0 });
}

mkdirSync('public/icons', { recursive: true });
const outputs: [string, number, number][] = [
  ['public/icons/icon-192.png', 192, 1],
  ['public/icons/icon-512.png', 512, 1],
  // Maskable: launchers crop up to a circle of 80 % of the size, so the drawing shrinks into it.
  ['public/icons/icon-maskable-512.png', 512, 0.72],
  ['public/icons/apple-touch-icon-180.png', 180, 1],
];
for (const [path, size, scale] of outputs) {
  const png = icon(size, scale);
  writeFileSync(path, png);
  console.log(`${path}: ${size}×${size}, ${png.length} bytes`);
}
