// Bitonic sort, one compare-exchange stage (k, j) over the padded key array: O(n log^2 n)
// work in log2(n) (log2(n) + 1) / 2 dispatches. Each thread owns one pair (i, i + j): i is
// the thread index with a zero bit inserted at log2(j). The pair is sorted ascending when
// bit k of i is clear, descending otherwise. Keys compare by cell, then by original index,
// so the result is unique and deterministic.

@group(0) @binding(0) var<uniform> stage: BitonicStage;
@group(0) @binding(1) var<storage, read_write> sortKeys: array<vec2u>;

fn keyLess(a: vec2u, b: vec2u) -> bool {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn bitonicStep(thread: Thread) {
  let t = threadIndex(thread);
  if (t >= stage.pairCount) {
    return;
  }
  let low = t & (stage.j - 1u);
  let i = ((t - low) << 1u) | low;
  let l = i | stage.j;
  let a = sortKeys[i];
  let b = sortKeys[l];
  let ascending = (i & stage.k) == 0u;
  if (keyLess(b, a) == ascending) {
    sortKeys[i] = b;
    sortKeys[l] = a;
  }
}
