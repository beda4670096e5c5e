// Prefix scan, down-pass: adds each block's scanned offset (the exclusive scan of the block
// totals, computed one level up) to every value of the block, turning per-block scans into
// a scan of the whole array.

const SCAN_BLOCK: u32 = 512u;

@group(0) @binding(0) var<uniform> level: ScanLevel;
@group(0) @binding(1) var<storage, read_write> data: array<u32>;
@group(0) @binding(2) var<storage, read> blockSums: array<u32>;

@compute @workgroup_size(256)
fn scanAddBlockSums(thread: Thread) {
  let blockIndex = workgroupIndex(thread);
  let first = blockIndex * SCAN_BLOCK + thread.lid;
  let offset = blockSums[blockIndex];
  if (first < level.length) {
    data[first] += offset;
  }
  if (first + 256u < level.length) {
    data[first + 256u] += offset;
  }
}
