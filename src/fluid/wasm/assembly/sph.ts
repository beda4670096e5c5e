// AssemblyScript (not TypeScript): the CPU solver's two hot passes with f32x4 SIMD.
// Built by `npm run build:wasm` (scripts/build-wasm.mjs) into src/fluid/wasm/generated/.
// The same physics as CpuSolver.computeDensities / computeAccelerations (src/fluid/cpuSolver.ts),
// which stays the reference; the arithmetic is f32 here, f64 there.
//
// Memory: no allocator (--runtime stub). The host (src/fluid/wasm/wasmKernels.ts) lays out every
// array in linear memory above the module's own data and passes the byte offsets to setLayout.
//   positions  vec4 (x, y, z, ρ)    velocities vec4 (vx, vy, vz, p)   the w lanes are written here
//   xs ys zs   the positions as structure of arrays, for the 4-candidates-at-a-time density scan
//   boundary   vec4 (x, y, z, Ψ) and its SoA bx by bz bpsi; body samples the same (bodyX ...)
//   cell starts (fluid, boundary, bodies), neighbour starts and lists (u32), ρ, p, accelerations vec4.

// Grid: cells of cellSize from the origin, nx × ny × nz, x fastest.
let ox: f64 = 0;
let oy: f64 = 0;
let oz: f64 = 0;
let cellSize: f64 = 1;
let nx: i32 = 1;
let ny: i32 = 1;
let nz: i32 = 1;

// Array offsets (bytes).
let positions: usize = 0;
let velocities: usize = 0;
let xs: usize = 0;
let ys: usize = 0;
let zs: usize = 0;
let cellStarts: usize = 0;
let boundary: usize = 0;
let bx: usize = 0;
let by: usize = 0;
let bz: usize = 0;
let bpsi: usize = 0;
let boundaryCellStarts: usize = 0;
let bodyX: usize = 0;
let bodyY: usize = 0;
let bodyZ: usize = 0;
let bodyPsi: usize = 0;
let bodyCellStarts: usize = 0;
let fluidStarts: usize = 0;
let boundaryStarts: usize = 0;
let bodyStarts: usize = 0;
let fluidList: usize = 0;
let boundaryList: usize = 0;
let bodyList: usize = 0;
let fluidCapacity: u32 = 0;
let boundaryCapacity: u32 = 0;
let bodyCapacity: u32 = 0;
let densities: usize = 0;
let pressures: usize = 0;
let accelerations: usize = 0;

export function setGrid(
  originX: f64,
  originY: f64,
  originZ: f64,
  size: f64,
  dimX: i32,
  dimY: i32,
  dimZ: i32,
): void {
  ox = originX;
  oy = originY;
  oz = originZ;
  cellSize = size;
  nx = dimX;
  ny = dimY;
  nz = dimZ;
}

export function setParticleLayout(
  pos: usize,
  vel: usize,
  x: usize,
  y: usize,
  z: usize,
  cells: usize,
  rho: usize,
  p: usize,
  acc: usize,
  fStarts: usize,
  bStarts: usize,
  sStarts: usize,
): void {
  positions = pos;
  velocities = vel;
  xs = x;
  ys = y;
  zs = z;
  cellStarts = cells;
  densities = rho;
  pressures = p;
  accelerations = acc;
  fluidStarts = fStarts;
  boundaryStarts = bStarts;
  bodyStarts = sStarts;
}

export function setBoundaryLayout(aos: usize, x: usize, y: usize, z: usize, psi: usize, cells: usize): void {
  boundary = aos;
  bx = x;
  by = y;
  bz = z;
  bpsi = psi;
  boundaryCellStarts = cells;
}

export function setBodyLayout(x: usize, y: usize, z: usize, psi: usize, cells: usize): void {
  bodyX = x;
  bodyY = y;
  bodyZ = z;
  bodyPsi = psi;
  bodyCellStarts = cells;
}

export function setLists(
  fluid: usize,
  fluidCap: u32,
  wall: usize,
  wallCap: u32,
  body: usize,
  bodyCap: u32,
): void {
  fluidList = fluid;
  fluidCapacity = fluidCap;
  boundaryList = wall;
  boundaryCapacity = wallCap;
  bodyList = body;
  bodyCapacity = bodyCap;
}

/** Splits `count` vec4s at `aos` into x, y, z (and w) arrays, padded with 4 zeros (the scans read past the end). */
export function toSoA(aos: usize, count: i32, x: usize, y: usize, z: usize, w: usize): void {
  for (let i = 0; i < count; i++) {
    const src = aos + ((<usize>i) << 4);
    const dst = (<usize>i) << 2;
    store<f32>(x + dst, load<f32>(src));
    store<f32>(y + dst, load<f32>(src, 4));
    store<f32>(z + dst, load<f32>(src, 8));
    if (w != 0) store<f32>(w + dst, load<f32>(src, 12));
  }
  for (let k = 0; k < 4; k++) {
    const dst = (<usize>(count + k)) << 2;
    store<f32>(x + dst, 0);
    store<f32>(y + dst, 0);
    store<f32>(z + dst, 0);
    if (w != 0) store<f32>(w + dst, 0);
  }
}

// The same clamped cell as GridGeometry.axisCell, in f64 so a particle falls in the cell the sort put it in.
function axisCell(value: f32, origin: f64, n: i32): i32 {
  const c = <i32>Math.floor((<f64>value - origin) / cellSize);
  return c < 0 ? 0 : c >= n ? n - 1 : c;
}

// The 9 x-rows of a particle's 27-cell neighbourhood: rowFirst[r], rowLast[r] (last cell included).
const rowFirst = memory.data(9 * 4);
const rowLast = memory.data(9 * 4);

function neighbourRows(xi: f32, yi: f32, zi: f32): i32 {
  const cx = axisCell(xi, ox, nx);
  const cy = axisCell(yi, oy, ny);
  const cz = axisCell(zi, oz, nz);
  const x0 = cx > 0 ? cx - 1 : 0;
  const x1 = cx < nx - 1 ? cx + 1 : nx - 1;
  let count = 0;
  for (let z = cz > 0 ? cz - 1 : 0, zEnd = cz < nz - 1 ? cz + 1 : nz - 1; z <= zEnd; z++) {
    for (let y = cy > 0 ? cy - 1 : 0, yEnd = cy < ny - 1 ? cy + 1 : ny - 1; y <= yEnd; y++) {
      const rowBase = nx * (y + ny * z);
      store<i32>(rowFirst + ((<usize>count) << 2), rowBase + x0);
      store<i32>(rowLast + ((<usize>count) << 2), rowBase + x1);
      count++;
    }
  }
  return count;
}

// Appending the lanes kept (bit k of a 4-bit mask) to a list without a branch per lane: a 16-entry
// table of byte shuffles packs them to the front of the index vector, which is stored whole; the cursor
// then moves by their count. (A branch on "any lane kept" mispredicted often; a store per lane chained
// every cursor update on the one before.)
const compactTable = memory.data(16 * 16);
for (let mask = 0; mask < 16; mask++) {
  let slot = 0;
  for (let lane = 0; lane < 4; lane++) {
    if (((mask >> lane) & 1) == 0) continue;
    for (let b = 0; b < 4; b++)
      store<u8>(compactTable + (mask << 4) + (slot << 2) + b, <u8>((lane << 2) + b));
    slot++;
  }
  for (; slot < 4; slot++)
    for (let b = 0; b < 4; b++) store<u8>(compactTable + (mask << 4) + (slot << 2) + b, <u8>b);
}

function append(list: usize, cursor: u32, indices: v128, mask: i32): u32 {
  v128.store(
    list + ((<usize>cursor) << 2),
    i8x16.swizzle(indices, v128.load(compactTable + ((<usize>mask) << 4))),
  );
  return cursor + <u32>popcnt(mask);
}

function hsum(v: v128): f32 {
  return (
    f32x4.extract_lane(v, 0) + f32x4.extract_lane(v, 1) + f32x4.extract_lane(v, 2) + f32x4.extract_lane(v, 3)
  );
}

/** The last scan's Σ w·(h − r)³; scan returns the list cursor, or OVERFLOW. */
let scanSum: f32 = 0;
const OVERFLOW: u32 = 0xffffffff;

/**
 * Scans the candidates in the neighbourhood's rows (cell starts `starts`, coordinates x, y, z as
 * structure of arrays) four at a time: Σ w·(h − r)³ over those within h into scanSum (w from
 * `weights`, or 1 when it is 0), and appends them to `list` from `cursor`, skipping `self`.
 */
function scan(
  rowCount: i32,
  starts: usize,
  x: usize,
  y: usize,
  z: usize,
  weights: usize,
  xi: v128,
  yi: v128,
  zi: v128,
  h: v128,
  h2: v128,
  list: usize,
  cursor: u32,
  capacity: u32,
  self: u32,
): u32 {
  let sum = f32x4.splat(0);
  let c = cursor;
  const lanes = i32x4(0, 1, 2, 3);
  const selfV = i32x4.splat(<i32>self);
  for (let r = 0; r < rowCount; r++) {
    const start = load<u32>(starts + ((<usize>load<i32>(rowFirst + ((<usize>r) << 2))) << 2));
    const end = load<u32>(starts + ((<usize>(load<i32>(rowLast + ((<usize>r) << 2)) + 1)) << 2));
    if (c + (end - start) + 4 > capacity) return OVERFLOW;
    const endV = i32x4.splat(<i32>end);
    for (let j = start; j < end; j += 4) {
      const at = (<usize>j) << 2;
      const dx = f32x4.sub(xi, v128.load(x + at));
      const dy = f32x4.sub(yi, v128.load(y + at));
      const dz = f32x4.sub(zi, v128.load(z + at));
      const r2 = f32x4.add(f32x4.add(f32x4.mul(dx, dx), f32x4.mul(dy, dy)), f32x4.mul(dz, dz));
      const index = i32x4.add(i32x4.splat(<i32>j), lanes);
      const inside = v128.and(f32x4.lt(r2, h2), i32x4.lt_s(index, endV));
      const w = f32x4.sub(h, f32x4.sqrt(r2));
      let w3 = f32x4.mul(f32x4.mul(w, w), w);
      if (weights != 0) w3 = f32x4.mul(w3, v128.load(weights + at));
      sum = f32x4.add(sum, v128.and(w3, inside));
      c = append(list, c, index, i32x4.bitmask(v128.andnot(inside, i32x4.eq(index, selfV))));
    }
  }
  scanSum = hsum(sum);
  return c;
}

/**
 * ρ and p of particles [0, n) and their neighbour lists (fluid without itself, boundary, body samples).
 * ρ_i = κ·(m Σ_j (h − r)³ + Σ_b Ψ_b (h − r)³); p_i = k(ρ_i − ρ0), clamped at 0 when `clamp`.
 * Also writes ρ into positions' w lane and p into velocities' w lane (the force pass gathers them).
 * Returns 0, or 1/2/3 when the fluid/boundary/body list is too short (grow it and call again).
 */
export function computeDensities(
  n: i32,
  hasBodies: bool,
  hf: f32,
  densityCoefficient: f64,
  m: f64,
  rho0: f64,
  k: f64,
  clamp: bool,
): i32 {
  const h = f32x4.splat(hf);
  const h2 = f32x4.splat(hf * hf);
  let fluidCursor: u32 = 0;
  let boundaryCursor: u32 = 0;
  let bodyCursor: u32 = 0;
  for (let i = 0; i < n; i++) {
    const at = (<usize>i) << 2;
    const xf = load<f32>(xs + at);
    const yf = load<f32>(ys + at);
    const zf = load<f32>(zs + at);
    const rowCount = neighbourRows(xf, yf, zf);
    store<u32>(fluidStarts + at, fluidCursor);
    store<u32>(boundaryStarts + at, boundaryCursor);
    store<u32>(bodyStarts + at, bodyCursor);
    const xi = f32x4.splat(xf);
    const yi = f32x4.splat(yf);
    const zi = f32x4.splat(zf);
    // prettier-ignore
    fluidCursor = scan(rowCount, cellStarts, xs, ys, zs, 0, xi, yi, zi, h, h2, fluidList, fluidCursor, fluidCapacity, <u32>i);
    if (fluidCursor == OVERFLOW) return 1;
    const fluidSum = scanSum;
    // prettier-ignore
    boundaryCursor = scan(rowCount, boundaryCellStarts, bx, by, bz, bpsi, xi, yi, zi, h, h2, boundaryList, boundaryCursor, boundaryCapacity, OVERFLOW);
    if (boundaryCursor == OVERFLOW) return 2;
    let boundarySum = scanSum;
    if (hasBodies) {
      // prettier-ignore
      bodyCursor = scan(rowCount, bodyCellStarts, bodyX, bodyY, bodyZ, bodyPsi, xi, yi, zi, h, h2, bodyList, bodyCursor, bodyCapacity, OVERFLOW);
      if (bodyCursor == OVERFLOW) return 3;
      boundarySum += scanSum;
    }
    const rho = densityCoefficient * (m * <f64>fluidSum + <f64>boundarySum);
    let p = k * (rho - rho0);
    if (clamp && p < 0) p = 0;
    store<f32>(densities + at, <f32>rho);
    store<f32>(pressures + at, <f32>p);
    store<f32>(positions + ((<usize>i) << 4), <f32>rho, 12);
    store<f32>(velocities + ((<usize>i) << 4), <f32>p, 12);
  }
  const end = (<usize>n) << 2;
  store<u32>(fluidStarts + end, fluidCursor);
  store<u32>(boundaryStarts + end, boundaryCursor);
  store<u32>(bodyStarts + end, bodyCursor);
  return 0;
}

// The force pass's constants (setForceParams).
let fh: f32 = 0;
let fEpsilonH2: f32 = 0;
let fPressureFactor: f64 = 0;
let fArtificialFactor: f64 = 0;
let fMuViscM: f64 = 0;
let fPressureC: f64 = 0;
let fBoundaryCorrection: f64 = 0;
let fWallDragScale: f64 = 0;
let gx: f64 = 0;
let gy: f64 = 0;
let gz: f64 = 0;

/**
 * pressureFactor = −m·C, artificialFactor = 2 m α c h spikyC, muViscM = μ·m·viscC, pressureC = C,
 * wallDragScale = μ·viscC/ρ0 when the walls are no-slip (else 0); C = spikyC · pressureGradientCorrection.
 */
export function setForceParams(
  h: f32,
  epsilonH2: f32,
  pressureFactor: f64,
  artificialFactor: f64,
  muViscM: f64,
  pressureC: f64,
  boundaryCorrection: f64,
  wallDragScale: f64,
  gravityX: f64,
  gravityY: f64,
  gravityZ: f64,
): void {
  fh = h;
  fEpsilonH2 = epsilonH2;
  fPressureFactor = pressureFactor;
  fArtificialFactor = artificialFactor;
  fMuViscM = muViscM;
  fPressureC = pressureC;
  fBoundaryCorrection = boundaryCorrection;
  fWallDragScale = wallDragScale;
  gx = gravityX;
  gy = gravityY;
  gz = gravityZ;
}

// A 4×4 transpose in two halves: lo(r0, r1) = (a0, b0, a1, b1), hi = (a2, b2, a3, b3) of rows a, b;
// then lane k of four rows is first(lo01, lo23) for k = 0, second(...) for 1, first(hi01, hi23) for 2 ...
function lo(a: v128, b: v128): v128 {
  return v128.shuffle<f32>(a, b, 0, 4, 1, 5);
}
function hi(a: v128, b: v128): v128 {
  return v128.shuffle<f32>(a, b, 2, 6, 3, 7);
}
function first(a: v128, b: v128): v128 {
  return v128.shuffle<f32>(a, b, 0, 1, 4, 5);
}
function second(a: v128, b: v128): v128 {
  return v128.shuffle<f32>(a, b, 2, 3, 6, 7);
}

/**
 * Accelerations of particles [0, n) from fluid neighbours (symmetric pressure, Müller's viscosity,
 * Monaghan's artificial viscosity), boundary samples (Akinci's −Ψ (p_i/ρ_i²) C ∇W, no-slip wall drag)
 * and gravity, four neighbours at a time; body samples are the host's (CpuSolver.bodyAcceleration).
 * Needs computeDensities first (its lists, and ρ, p in the w lanes).
 */
export function computeAccelerations(n: i32): void {
  const h = f32x4.splat(fh);
  const epsilonH2 = f32x4.splat(fEpsilonH2);
  const zero = f32x4.splat(0);
  const lanes = i32x4(0, 1, 2, 3);
  for (let i = 0; i < n; i++) {
    const pAt = (<usize>i) << 4;
    const self = v128.load(positions + pAt);
    const selfVel = v128.load(velocities + pAt);
    const xf = f32x4.extract_lane(self, 0);
    const yf = f32x4.extract_lane(self, 1);
    const zf = f32x4.extract_lane(self, 2);
    const rhoif = f32x4.extract_lane(self, 3);
    const vxf = f32x4.extract_lane(selfVel, 0);
    const vyf = f32x4.extract_lane(selfVel, 1);
    const vzf = f32x4.extract_lane(selfVel, 2);
    const pif = f32x4.extract_lane(selfVel, 3);
    const piOverRho2 = <f64>pif / (<f64>rhoif * <f64>rhoif);
    const xi = f32x4.splat(xf);
    const yi = f32x4.splat(yf);
    const zi = f32x4.splat(zf);
    const vxi = f32x4.splat(vxf);
    const vyi = f32x4.splat(vyf);
    const vzi = f32x4.splat(vzf);
    const rhoi = f32x4.splat(rhoif);
    const piRho2 = f32x4.splat(<f32>piOverRho2);
    let px = zero;
    let py = zero;
    let pz = zero;
    let vx = zero;
    let vy = zero;
    let vz = zero;
    let ax = zero;
    let ay = zero;
    let az = zero;
    const at = (<usize>i) << 2;
    const fStart = load<u32>(fluidStarts + at);
    const fEnd = load<u32>(fluidStarts + at + 4);
    const selfIndex = i32x4.splat(i);
    const fEndV = i32x4.splat(<i32>fEnd);
    for (let s = fStart; s < fEnd; s += 4) {
      // Lanes past the list's end take the particle itself: r = 0 there, and r = 0 pairs count 0.
      const inList = i32x4.lt_s(i32x4.add(i32x4.splat(<i32>s), lanes), fEndV);
      const js = v128.bitselect(v128.load(fluidList + ((<usize>s) << 2)), selfIndex, inList);
      const j0 = (<usize>i32x4.extract_lane(js, 0)) << 4;
      const j1 = (<usize>i32x4.extract_lane(js, 1)) << 4;
      const j2 = (<usize>i32x4.extract_lane(js, 2)) << 4;
      const j3 = (<usize>i32x4.extract_lane(js, 3)) << 4;
      const p0 = v128.load(positions + j0);
      const p1 = v128.load(positions + j1);
      const p2 = v128.load(positions + j2);
      const p3 = v128.load(positions + j3);
      const plo01 = lo(p0, p1);
      const plo23 = lo(p2, p3);
      const phi01 = hi(p0, p1);
      const phi23 = hi(p2, p3);
      const dx = f32x4.sub(xi, first(plo01, plo23));
      const dy = f32x4.sub(yi, second(plo01, plo23));
      const dz = f32x4.sub(zi, first(phi01, phi23));
      const rhoj = second(phi01, phi23);
      const u0 = v128.load(velocities + j0);
      const u1 = v128.load(velocities + j1);
      const u2 = v128.load(velocities + j2);
      const u3 = v128.load(velocities + j3);
      const ulo01 = lo(u0, u1);
      const ulo23 = lo(u2, u3);
      const uhi01 = hi(u0, u1);
      const uhi23 = hi(u2, u3);
      const pj = second(uhi01, uhi23);
      const r2 = f32x4.add(f32x4.add(f32x4.mul(dx, dx), f32x4.mul(dy, dy)), f32x4.mul(dz, dz));
      const valid = f32x4.gt(r2, zero); // coincident: the spiky gradient is taken as 0
      const dist = f32x4.sqrt(r2);
      const q = f32x4.sub(h, dist);
      // One division for three: 1/r, 1/ρ_j and 1/((r² + 0.01h²)(ρ_i + ρ_j)) from 1/(their product).
      const artificialDenominator = f32x4.mul(f32x4.add(r2, epsilonH2), f32x4.add(rhoi, rhoj));
      const distRhoj = f32x4.mul(dist, rhoj);
      const inverse = f32x4.div(f32x4.splat(1), f32x4.mul(distRhoj, artificialDenominator));
      const invRhoj = f32x4.mul(f32x4.mul(dist, artificialDenominator), inverse);
      const gradient = f32x4.mul(f32x4.mul(q, q), f32x4.mul(f32x4.mul(rhoj, artificialDenominator), inverse));
      const invArtificial = f32x4.mul(distRhoj, inverse);
      const pressureScale = v128.and(
        f32x4.mul(f32x4.add(piRho2, f32x4.mul(f32x4.mul(pj, invRhoj), invRhoj)), gradient),
        valid,
      );
      px = f32x4.add(px, f32x4.mul(pressureScale, dx));
      py = f32x4.add(py, f32x4.mul(pressureScale, dy));
      pz = f32x4.add(pz, f32x4.mul(pressureScale, dz));
      const dvx = f32x4.sub(first(ulo01, ulo23), vxi);
      const dvy = f32x4.sub(second(ulo01, ulo23), vyi);
      const dvz = f32x4.sub(first(uhi01, uhi23), vzi);
      const viscScale = v128.and(f32x4.mul(q, invRhoj), valid);
      vx = f32x4.add(vx, f32x4.mul(viscScale, dvx));
      vy = f32x4.add(vy, f32x4.mul(viscScale, dvy));
      vz = f32x4.add(vz, f32x4.mul(viscScale, dvz));
      // v_ij·r_ij with v_ij = v_i − v_j: negative while the pair approaches.
      const approach = f32x4.neg(
        f32x4.add(f32x4.add(f32x4.mul(dvx, dx), f32x4.mul(dvy, dy)), f32x4.mul(dvz, dz)),
      );
      const artificialScale = v128.and(
        f32x4.mul(f32x4.mul(approach, gradient), invArtificial),
        v128.and(valid, f32x4.lt(approach, zero)),
      );
      ax = f32x4.add(ax, f32x4.mul(artificialScale, dx));
      ay = f32x4.add(ay, f32x4.mul(artificialScale, dy));
      az = f32x4.add(az, f32x4.mul(artificialScale, dz));
    }
    let wbx = zero;
    let wby = zero;
    let wbz = zero;
    let wallWeight = zero;
    const bStart = load<u32>(boundaryStarts + at);
    const bEnd = load<u32>(boundaryStarts + at + 4);
    const bEndV = i32x4.splat(<i32>bEnd);
    for (let s = bStart; s < bEnd; s += 4) {
      // Lanes past the list's end read sample 0 and are masked out.
      const inList = i32x4.lt_s(i32x4.add(i32x4.splat(<i32>s), lanes), bEndV);
      const bs = v128.and(v128.load(boundaryList + ((<usize>s) << 2)), inList);
      const b0 = v128.load(boundary + ((<usize>i32x4.extract_lane(bs, 0)) << 4));
      const b1 = v128.load(boundary + ((<usize>i32x4.extract_lane(bs, 1)) << 4));
      const b2 = v128.load(boundary + ((<usize>i32x4.extract_lane(bs, 2)) << 4));
      const b3 = v128.load(boundary + ((<usize>i32x4.extract_lane(bs, 3)) << 4));
      const blo01 = lo(b0, b1);
      const blo23 = lo(b2, b3);
      const bhi01 = hi(b0, b1);
      const bhi23 = hi(b2, b3);
      const dx = f32x4.sub(xi, first(blo01, blo23));
      const dy = f32x4.sub(yi, second(blo01, blo23));
      const dz = f32x4.sub(zi, first(bhi01, bhi23));
      const psi = second(bhi01, bhi23);
      const r2 = f32x4.add(f32x4.add(f32x4.mul(dx, dx), f32x4.mul(dy, dy)), f32x4.mul(dz, dz));
      const valid = v128.and(f32x4.gt(r2, zero), inList);
      const dist = f32x4.sqrt(r2);
      const q = f32x4.sub(h, dist);
      const psiQ = f32x4.mul(psi, q);
      const scale = v128.and(f32x4.div(f32x4.mul(psiQ, q), dist), valid);
      wbx = f32x4.add(wbx, f32x4.mul(scale, dx));
      wby = f32x4.add(wby, f32x4.mul(scale, dy));
      wbz = f32x4.add(wbz, f32x4.mul(scale, dz));
      wallWeight = f32x4.add(wallWeight, v128.and(psiQ, valid));
    }
    // a = −m·C·Σ(...) + (μ/ρ_i)·m·viscC·Σ(...) + artificial − (p_i/ρ_i²)·C·ΣΨ(...) + g (as CpuSolver).
    const invRhoi = 1 / <f64>rhoif;
    const viscosityFactor = fMuViscM * invRhoi;
    const boundaryFactor = -piOverRho2 * fPressureC * fBoundaryCorrection;
    const wallDrag = fWallDragScale * invRhoi * <f64>hsum(wallWeight);
    const accX =
      fPressureFactor * <f64>hsum(px) +
      viscosityFactor * <f64>hsum(vx) +
      fArtificialFactor * <f64>hsum(ax) +
      boundaryFactor * <f64>hsum(wbx) -
      wallDrag * <f64>vxf +
      gx;
    const accY =
      fPressureFactor * <f64>hsum(py) +
      viscosityFactor * <f64>hsum(vy) +
      fArtificialFactor * <f64>hsum(ay) +
      boundaryFactor * <f64>hsum(wby) -
      wallDrag * <f64>vyf +
      gy;
    const accZ =
      fPressureFactor * <f64>hsum(pz) +
      viscosityFactor * <f64>hsum(vz) +
      fArtificialFactor * <f64>hsum(az) +
      boundaryFactor * <f64>hsum(wbz) -
      wallDrag * <f64>vzf +
      gz;
    v128.store(accelerations + pAt, f32x4(<f32>accX, <f32>accY, <f32>accZ, 0));
  }
}
