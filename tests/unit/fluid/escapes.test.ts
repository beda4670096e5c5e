import { describe, expect, it } from 'vitest';
import { CpuSolver, ESCAPE_RECOUNT_SECONDS } from '../../../src/fluid/cpuSolver';
import { pinnedParticlesSetup } from './escapes';

describe('particles caught outside the walls (CPU reference)', () => {
  it('a particle pinned against the safety net counts once each ESCAPE_RECOUNT_SECONDS, its particle-steps every step', () => {
    const solver = new CpuSolver(pinnedParticlesSetup());
    const duration = 2.5 * ESCAPE_RECOUNT_SECONDS;
    solver.advance(duration);
    // Each of the ten is caught nearly every step (gravity takes it through the floor, the net puts
    // it back with 0.3 of its speed, which now and then carries it clear for a step)…
    expect(solver.escaped).toBeGreaterThanOrEqual(0.9 * 10 * solver.stepCount);
    expect(solver.escaped).toBeLessThanOrEqual(10 * solver.stepCount);
    // …and counts as a particle that left at its first catch, then once more each recount time.
    expect(solver.escapedParticles).toBe(10 * Math.ceil(duration / ESCAPE_RECOUNT_SECONDS));
    // Resting on the net (the domain's floor), as pinned.
    for (let i = 0; i < 10; i++)
      expect(solver.positions[4 * i + 1] - solver.domain.min[1]).toBeLessThan(1e-3);
  });
});
