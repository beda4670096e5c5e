// Diffuse material, pass 1 of 3 (diffuse/potentials.ts surfaceNormals): the outward surface normal
// of every fluid slot after the step, unnormalised, n_i = sum_j V_j |grad W_spiky| (x_i - x_j)/r over
// fluid (V = m / rho_j) and wall samples (V = Psi / rho0), so it points away from the fluid and a
// particle beside a wall is no surface. w holds h |n|: the surface test of diffuseSpawn.
// Reads the integrated positions in the slots of the step's sort, which cellStarts still index.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read> densities: array<f32>;
@group(0) @binding(3) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(4) var<storage, read> boundary: array<vec4f>;
@group(0) @binding(5) var<storage, read> boundaryCellStarts: array<u32>;
@group(0) @binding(6) var<storage, read_write> diffuseNormals: array<vec4f>;

const PI: f32 = 3.14159265358979;

#include neighbourWalk.wgsl

// Slot i, and its unscaled normal (visitRow adds to it).
var<private> xi: vec3f;
var<private> n: vec3f;

@compute @workgroup_size(WORKGROUP_SIZE)
fn diffuseSurface(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  xi = positions[i].xyz;
  walkNeighbourRows(xi);
  // |grad W_spiky| = 45 / (pi h^6) (h - r)^2, its constant applied once.
  let h = params.h;
  let h3 = h * h * h;
  let normal = n * (45.0 / (PI * h3 * h3));
  diffuseNormals[i] = vec4f(normal, h * length(normal));
}

// One x-row of cells: its fluid neighbours and wall samples.
fn visitRow(first: u32, end: u32) {
  let h = params.h;
  for (var j = cellStarts[first]; j < cellStarts[end]; j++) {
    let d = xi - positions[j].xyz;
    let r2 = dot(d, d);
    if (r2 < params.h2 && r2 > 0.0) {
      let r = sqrt(r2);
      n += d * (params.particleMass / densities[j] * (h - r) * (h - r) / r);
    }
  }
  for (var b = boundaryCellStarts[first]; b < boundaryCellStarts[end]; b++) {
    let s = boundary[b];
    let d = xi - s.xyz;
    let r2 = dot(d, d);
    if (r2 < params.h2 && r2 > 0.0) {
      let r = sqrt(r2);
      n += d * (s.w / params.restDensity * (h - r) * (h - r) / r);
    }
  }
}
