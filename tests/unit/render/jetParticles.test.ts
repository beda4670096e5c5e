import { describe, expect, it } from 'vitest';
import { JET_PARTICLE_BUDGET, JetParticles } from '../../../src/render/waterSurface/jetParticles';

const G = 9.81;
// Level 4's dry-land geysers.
const LEVEL4 = { position: [0, 5, 90] as const, radius: 1.5, height: 7 };

function visible(jet: JetParticles): number[] {
  const out: number[] = [];
  for (let i = 0; i < jet.count; i++) if (jet.positions[4 * i + 1] >= jet.jet.position[1]) out.push(i);
  return out;
}

describe('a dry-land geyser drawn as a jet of water', () => {
  it('leaves the nozzle at √(2gH) and its water rises to the geyser height, no higher', () => {
    const jet = new JetParticles(LEVEL4, G);
    expect(jet.speed).toBeCloseTo(Math.sqrt(2 * G * 7), 9);
    let top = -Infinity;
    // Sampled every 2 ms across two cycles: the apex is missed by at most g·(1 ms)²/2.
    for (let t = 3; t < 6; t += 0.002) {
      jet.update(t);
      for (const i of visible(jet)) top = Math.max(top, jet.positions[4 * i + 1] - LEVEL4.position[1]);
    }
    expect(top).toBeLessThanOrEqual(7 + 1e-4);
    expect(top).toBeGreaterThan(7 - 0.01);
  });

  it('moves each particle ballistically: its velocity is the rate of change of its position', () => {
    const jet = new JetParticles(LEVEL4, G);
    const dt = 1e-4;
    jet.update(4 - dt);
    const before = jet.positions.slice();
    jet.update(4 + dt);
    const after = jet.positions.slice();
    jet.update(4);
    let checked = 0;
    for (const i of visible(jet)) {
      // Skip the slots reused in between (a new disc at the nozzle).
      if (Math.abs(after[4 * i + 1] - before[4 * i + 1]) > 0.1) continue;
      for (let a = 0; a < 3; a++) {
        const rate = (after[4 * i + a] - before[4 * i + a]) / (2 * dt);
        // Float32 positions near 90 m are good to 8e-6 m: over 2e-4 s that is 0.04 m/s.
        expect(Math.abs(rate - jet.velocities[4 * i + a])).toBeLessThan(0.08);
      }
      checked++;
    }
    expect(checked).toBeGreaterThan(jet.count / 2);
  });

  it('carries the nozzle’s volume flux π r² v, each particle standing for a spacing cubed', () => {
    // At one speed (no break-up), so a particle's age is told by its vertical speed.
    const jet = new JetParticles(LEVEL4, G, undefined, 0);
    expect(jet.count).toBeLessThanOrEqual(JET_PARTICLE_BUDGET);
    // Count the discs that leave the nozzle in one second: particles whose age is under 1/v·s.
    jet.update(5);
    const young = visible(jet).filter((i) => jet.velocities[4 * i + 1] > jet.speed - G * 1).length;
    const flux = young * jet.spacing ** 3; // m³ in one second
    // Whole discs of whole points: within two discs' worth of the continuous flux.
    expect(flux).toBeGreaterThan(Math.PI * 1.5 ** 2 * jet.speed * 0.85);
    expect(flux).toBeLessThan(Math.PI * 1.5 ** 2 * jet.speed * 1.05);
  });

  it('is off while its period says so, and its water falls out of the air', () => {
    const jet = new JetParticles({ ...LEVEL4, period: 6, duty: 0.5 }, G);
    jet.update(2.9);
    expect(visible(jet).length).toBeGreaterThan(jet.count / 2);
    // Off from 3 s; 1.35 rise times later every disc is gone.
    jet.update(3 + 1.4 * (jet.speed / G));
    expect(visible(jet).length).toBe(0);
    jet.update(6.5);
    expect(visible(jet).length).toBeGreaterThan(0);
  });

  it('refuses a jet that cannot exist', () => {
    expect(() => new JetParticles({ ...LEVEL4, height: 0 }, G)).toThrow(/positive/);
  });
});
