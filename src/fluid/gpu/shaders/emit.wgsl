// Emitters (CpuSolver.runEmitters), after integrate: a particle in an active nozzle's piston takes
// the jet's velocity; a particle inside an emitter's sink is claimed with an atomicAdd on that
// emitter's counter and, while claims remain this step (emitCount), re-placed at disk point
// slot % diskCount, slot / diskCount disks back along the jet, at the jet's velocity. Claims are
// in atomic order, so which sink particles move differs from the CPU's (which takes them in slot
// order); the flux and the count do not. stats[5] counts particles emitted (fewer than asked when a
// sink held too few).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read_write> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> velocities: array<vec4f>;
@group(0) @binding(3) var<storage, read> emitters: array<Emitter>;
@group(0) @binding(4) var<storage, read> emitterDisks: array<vec4f>;
@group(0) @binding(5) var<storage, read_write> emitterClaims: array<atomic<u32>>;
@group(0) @binding(6) var<storage, read_write> stats: array<atomic<u32>>;

fn inBox(p: vec3f, lo: vec3f, hi: vec3f) -> bool {
  return all(p >= lo) && all(p <= hi);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn emit(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  let x = positions[i].xyz;
  for (var e = 0u; e < params.emitterCount; e++) {
    let em = emitters[e];
    if (em.isOn == 0u) {
      continue;
    }
    let rel = x - em.position;
    let along = dot(rel, em.direction);
    let radial2 = dot(rel, rel) - along * along;
    if (along >= 0.0 && along < em.pistonLength && radial2 <= em.radius * em.radius) {
      velocities[i] = vec4f(em.speed * em.direction, velocities[i].w);
      return;
    }
  }
  for (var e = 0u; e < params.emitterCount; e++) {
    let em = emitters[e];
    if (em.emitCount == 0u || !inBox(x, em.sinkMin, em.sinkMax)) {
      continue;
    }
    let slot = atomicAdd(&emitterClaims[e], 1u);
    if (slot >= em.emitCount) {
      continue;
    }
    let disk = slot / em.diskCount;
    let offset = em.firstOffset - f32(disk) * em.spacing;
    let p = em.position + emitterDisks[em.diskStart + slot % em.diskCount].xyz + offset * em.direction;
    positions[i] = vec4f(p, positions[i].w);
    velocities[i] = vec4f(em.speed * em.direction, velocities[i].w);
    atomicAdd(&stats[5], 1u);
    return;
  }
}
