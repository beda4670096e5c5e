/**
 * xorshift32: a small deterministic generator in [0, 1), so jittered scenes and test clouds are
 * reproducible bit for bit.
 */
export function xorshift32(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 4294967296;
  };
}
