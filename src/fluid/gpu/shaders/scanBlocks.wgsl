// Prefix scan, up-pass: an exclusive scan of each block of 512 values, in place, with each
// block's total written to blockSums (the next level scans those). 256 threads load two
// values each, Hillis-Steele over the 256 pair sums in workgroup memory, then write back.
// Levels repeat until one block remains, so any number of cells is handled.

const SCAN_THREADS: u32 = 256u;

@group(0) @binding(0) var<uniform> level: ScanLevel;
@group(0) @binding(1) var<storage, read_write> data: array<u32>;
@group(0) @binding(2) var<storage, read_write> blockSums: array<u32>;

var<workgroup> sums: array<u32, SCAN_THREADS>;

@compute @workgroup_size(SCAN_THREADS)
fn scanBlocks(thread: Thread) {
  let blockIndex = workgroupIndex(thread);
  let first = 2u * (blockIndex * SCAN_THREADS + thread.lid);
  var a = 0u;
  var b = 0u;
  if (first < level.length) {
    a = data[first];
  }
  if (first + 1u < level.length) {
    b = data[first + 1u];
  }
  let own = a + b;
  sums[thread.lid] = own;
  workgroupBarrier();
  // Inclusive Hillis-Steele scan; read, barrier, write, barrier keeps it race-free.
  for (var offset = 1u; offset < SCAN_THREADS; offset = offset << 1u) {
    var add = 0u;
    if (thread.lid >= offset) {
      add = sums[thread.lid - offset];
    }
    workgroupBarrier();
    sums[thread.lid] = sums[thread.lid] + add;
    workgroupBarrier();
  }
  let before = sums[thread.lid] - own;
  if (first < level.length) {
    data[first] = before;
  }
  if (first + 1u < level.length) {
    data[first + 1u] = before + a;
  }
  if (thread.lid == SCAN_THREADS - 1u && 2u * blockIndex * SCAN_THREADS < level.length) {
    blockSums[blockIndex] = sums[thread.lid];
  }
}
