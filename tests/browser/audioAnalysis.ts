/**
 * Audio analysis for the music test, in Node: RMS and peak, and a chroma (energy per pitch
 * class) per window from a Hann-windowed FFT. Kept apart from the game's code so the test
 * does not grade the music with the music's own theory.
 */

export function rms(x: Float32Array, from = 0, to = x.length): number {
  let s = 0;
  for (let i = from; i < to; i++) s += x[i] * x[i];
  return Math.sqrt(s / Math.max(1, to - from));
}

export function peak(x: Float32Array): number {
  let p = 0;
  for (const v of x) p = Math.max(p, Math.abs(v));
  return p;
}

/** In-place radix-2 FFT of (re, im); n a power of two. */
function fft(re: Float64Array, im: Float64Array): void {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      [re[i], re[j]] = [re[j], re[i]];
      [im[i], im[j]] = [im[j], im[i]];
    }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const angle = (-2 * Math.PI) / len;
    for (let i = 0; i < n; i += len)
      for (let k = 0; k < len / 2; k++) {
        const wr = Math.cos(angle * k);
        const wi = Math.sin(angle * k);
        const a = i + k;
        const b = a + len / 2;
        const xr = re[b] * wr - im[b] * wi;
        const xi = re[b] * wi + im[b] * wr;
        re[b] = re[a] - xr;
        im[b] = im[a] - xi;
        re[a] += xr;
        im[a] += xi;
      }
  }
}

export interface ChromaFrame {
  /** Centre of the window, s. */
  time: number;
  /** Power per pitch class (0 = C), normalised to a maximum of 1. */
  chroma: number[];
  /** Total chroma power before normalising. */
  power: number;
  /** Power-weighted mean frequency of the bins between lowHz and highHz (geometric: mean log), Hz. */
  centroidHz: number;
}

/**
 * Chroma per window of `size` samples (hop = size): FFT bins between `lowHz` and `highHz` whose
 * frequency lies within 0.35 semitone of an equal-tempered note add their power to its pitch class.
 */
export function chromagram(
  x: Float32Array,
  sampleRate: number,
  size = 8192,
  lowHz = 100,
  highHz = 3000,
): ChromaFrame[] {
  const frames: ChromaFrame[] = [];
  const re = new Float64Array(size);
  const im = new Float64Array(size);
  for (let start = 0; start + size <= x.length; start += size) {
    for (let i = 0; i < size; i++) {
      re[i] = x[start + i] * (0.5 - 0.5 * Math.cos((2 * Math.PI * i) / (size - 1)));
      im[i] = 0;
    }
    fft(re, im);
    const chroma = new Array<number>(12).fill(0);
    let logSum = 0;
    let powerSum = 0;
    for (let k = 1; k < size / 2; k++) {
      const f = (k * sampleRate) / size;
      if (f < lowHz || f > highHz) continue;
      const p = re[k] * re[k] + im[k] * im[k];
      logSum += p * Math.log2(f);
      powerSum += p;
      const midi = 69 + 12 * Math.log2(f / 440);
      const nearest = Math.round(midi);
      if (Math.abs(midi - nearest) > 0.35) continue;
      chroma[((nearest % 12) + 12) % 12] += p;
    }
    const max = Math.max(...chroma);
    frames.push({
      time: (start + size / 2) / sampleRate,
      chroma: chroma.map((c) => (max > 0 ? c / max : 0)),
      power: chroma.reduce((s, c) => s + c, 0),
      centroidHz: powerSum > 0 ? 2 ** (logSum / powerSum) : 0,
    });
  }
  return frames;
}

/** The pitch classes at least `fraction` of the frame's strongest. */
export function activePitchClasses(frame: ChromaFrame, fraction: number): number[] {
  return frame.chroma.flatMap((c, pc) => (c >= fraction ? [pc] : []));
}

/** Lydian scale on `root`, written out here (1 2 3 #4 5 6 7), independently of the game's tonal use. */
export function lydian(root: number): number[] {
  return [0, 2, 4, 6, 7, 9, 11].map((s) => (root + s) % 12);
}

/** Roots of the lydian scales that contain every pitch class in `pcs`. */
export function lydianFits(pcs: number[]): number[] {
  return [...Array(12).keys()].filter((root) => pcs.every((pc) => lydian(root).includes(pc)));
}

/** Cosine distance between two chroma vectors (0 = same shape, 1 = orthogonal). */
export function chromaDistance(a: number[], b: number[]): number {
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < 12; i++) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return 1 - ab / Math.sqrt(Math.max(1e-30, aa * bb));
}

export function decodeFloat32(base64: string): Float32Array {
  const bytes = Buffer.from(base64, 'base64');
  return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4).slice();
}
