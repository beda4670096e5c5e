// Accelerations (CpuSolver.computeAccelerations), with the common factors applied once:
//   a_i = -m C sum_j (p_i/rho_i^2 + p_j/rho_j^2) (h - r)^2 r/|r|     pressure (symmetric)
//       + (mu / rho_i) m C_visc sum_j (v_j - v_i) (h - r) / rho_j     physical viscosity
//       + A sum_{j: v_ij.r_ij < 0} v_ij.r_ij (h - r)^2 / (|r| (r^2 + 0.01 h^2) (rho_i + rho_j)) r
//                                                                     Monaghan, approaching pairs only
//       - (p_i/rho_i^2) C beta sum_b Psi_b (h - r)^2 r/|r|            boundary pressure (Akinci, beta: boundary.ts)
//       - (mu / rho_i) / rho0 C_visc sum_b Psi_b (h - r) v_i           no-slip walls only (v_b = 0)
//       + g,
// A = 2 m alpha c h C_spiky (artificialViscosityFactor).
// C = C_spiky * pressureGradientCorrection (computed on the CPU: pressureGradientCoefficient).
// Pairs at r = 0 (i itself) or r >= h are skipped, as on the CPU.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> sortedVelocities: array<vec4f>;
@group(0) @binding(3) var<storage, read> densities: array<f32>;
@group(0) @binding(4) var<storage, read> pressures: array<f32>;
@group(0) @binding(5) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(6) var<storage, read> boundary: array<vec4f>;
@group(0) @binding(7) var<storage, read> boundaryCellStarts: array<u32>;
@group(0) @binding(8) var<storage, read_write> accelerations: array<vec4f>;

#include neighbourWalk.wgsl

// Particle i, and its sums over the neighbourhood (visitRow adds to them).
var<private> xi: vec3f;
var<private> vi: vec3f;
var<private> rhoi: f32;
var<private> piOverRho2: f32;
var<private> pressureSum: vec3f;
var<private> viscositySum: vec3f;
var<private> artificialSum: vec3f;
var<private> boundarySum: vec3f;
var<private> boundaryViscosityWeight: f32;

@compute @workgroup_size(WORKGROUP_SIZE)
fn forces(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  xi = sortedPositions[i].xyz;
  vi = sortedVelocities[i].xyz;
  rhoi = densities[i];
  piOverRho2 = pressures[i] / (rhoi * rhoi);
  walkNeighbourRows(xi);
  let m = params.particleMass;
  let rho0 = params.restDensity;
  let pressureC = params.pressureGradientCoefficient;
  let muOverRhoi = params.viscosity / rhoi;
  let pressureFactor = -m * pressureC;
  let viscosityFactor = muOverRhoi * m * params.viscosityLaplacianCoefficient;
  let boundaryFactor = -piOverRho2 * params.boundaryPressureCoefficient;
  let wallDrag = select(0.0, (muOverRhoi / rho0) * params.viscosityLaplacianCoefficient * boundaryViscosityWeight,
    params.noSlip != 0u);
  let a = pressureFactor * pressureSum + viscosityFactor * viscositySum
    + params.artificialViscosityFactor * artificialSum + boundaryFactor * boundarySum - wallDrag * vi
    + params.gravity;
  accelerations[i] = vec4f(a, 0.0);
}

// One x-row of cells: its fluid neighbours and wall samples.
fn visitRow(first: u32, end: u32) {
  let h = params.h;
  // The density pass's criterion r^2 < h^2 (the CPU reuses that pass's neighbour lists).
  let h2 = params.h2;
  let epsilonH2 = 0.01 * params.h2;
  for (var j = cellStarts[first]; j < cellStarts[end]; j++) {
    let d = xi - sortedPositions[j].xyz;
    let r2 = dot(d, d);
    if (r2 >= h2 || r2 == 0.0) {
      continue;
    }
    let dist = sqrt(r2);
    let q = h - dist;
    let rhoj = densities[j];
    let invRhoj = 1.0 / rhoj;
    let gradient = (q * q) / dist;
    pressureSum += ((piOverRho2 + pressures[j] * invRhoj * invRhoj) * gradient) * d;
    let dv = sortedVelocities[j].xyz - vi;
    viscositySum += (q * invRhoj) * dv;
    let approach = -dot(dv, d);
    if (approach < 0.0) {
      artificialSum += ((approach * gradient) / ((r2 + epsilonH2) * (rhoi + rhoj))) * d;
    }
  }
  for (var b = boundaryCellStarts[first]; b < boundaryCellStarts[end]; b++) {
    let s = boundary[b];
    let d = xi - s.xyz;
    let r2 = dot(d, d);
    if (r2 >= h2 || r2 == 0.0) {
      continue;
    }
    let dist = sqrt(r2);
    let q = h - dist;
    boundarySum += ((s.w * q * q) / dist) * d;
    boundaryViscosityWeight += s.w * q;
  }
}
