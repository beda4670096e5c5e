// Density and pressure (CpuSolver.computeDensities): rho_i = W0 (m sum_j (h - r)^3
// + sum_b Psi_b (h - r)^3), W0 = kappa 15 / (pi h^6): spiky, the kernel whose gradient the forces use;
// the fluid sum includes i itself, the boundary term is Akinci's Psi-weighted sum over wall and
// body samples; p_i = k (rho_i - rho0), clamped at 0 when clampNegativePressure.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(3) var<storage, read> boundary: array<vec4f>;
@group(0) @binding(4) var<storage, read> boundaryCellStarts: array<u32>;
@group(0) @binding(5) var<storage, read_write> densities: array<f32>;
@group(0) @binding(6) var<storage, read_write> pressures: array<f32>;
// Rigid bodies' samples, 3 vec4 each (x, Psi; velocity, body; arm), sorted by cell every step.
@group(0) @binding(7) var<storage, read> bodySamples: array<vec4f>;
@group(0) @binding(8) var<storage, read> bodyCellStarts: array<u32>;

#include neighbourWalk.wgsl

// The particle whose neighbours are summed, and its sums (visitRow adds to them).
var<private> xi: vec3f;
var<private> fluidSum: f32;
var<private> boundarySum: f32;

@compute @workgroup_size(WORKGROUP_SIZE)
fn density(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  xi = sortedPositions[i].xyz;
  walkNeighbourRows(xi);
  let rho = params.densityCoefficient * (params.particleMass * fluidSum + boundarySum);
  densities[i] = rho;
  var p = params.stiffness * (rho - params.restDensity);
  if (params.clampNegativePressure != 0u && p < 0.0) {
    p = 0.0;
  }
  pressures[i] = p;
}

// One x-row of cells: its fluid, wall and body samples within h (the same cell bounds each).
fn visitRow(first: u32, end: u32) {
  let h = params.h;
  let h2 = params.h2;
  for (var j = cellStarts[first]; j < cellStarts[end]; j++) {
    let d = xi - sortedPositions[j].xyz;
    let r2 = dot(d, d);
    if (r2 < h2) {
      let w = h - sqrt(r2);
      fluidSum += w * w * w;
    }
  }
  for (var b = boundaryCellStarts[first]; b < boundaryCellStarts[end]; b++) {
    let s = boundary[b];
    let d = xi - s.xyz;
    let r2 = dot(d, d);
    if (r2 < h2) {
      let w = h - sqrt(r2);
      boundarySum += s.w * w * w * w;
    }
  }
  for (var b = bodyCellStarts[first]; b < bodyCellStarts[end]; b++) {
    let s = bodySamples[3u * b];
    let d = xi - s.xyz;
    let r2 = dot(d, d);
    if (r2 < h2) {
      let w = h - sqrt(r2);
      boundarySum += s.w * w * w * w;
    }
  }
}
