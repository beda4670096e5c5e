import type { Vec3 } from '../core/vec';

/**
 * Havok moves a free dynamic body through a step by its end-of-step velocity plus 3/8 of that
 * step's gravity, (v + 3/8·g·Δt)·Δt, while the velocity it reports is v. Measured
 * (tests/unit/physics/movingVelocity.test.ts): for any mass, a falling or floating body's
 * displacement per step runs 3/8·g·Δt = 0.031 m/s ahead of its velocity; applied forces move it
 * by their full Δv; resting on a floor, the contact cancels gravity before the move and the lead
 * is 0. So a ball floating at rest reports −0.031 m/s.
 */
export function havokGravityLead(gravity: number, stepSeconds: number): number {
  return (3 / 8) * gravity * stepSeconds;
}

/**
 * The velocity at which Havok will move each body through the next step: its reported velocity
 * plus the lead its last step showed (displacement per step minus velocity, kept between 0 and
 * havokGravityLead: a teleport or a landing shows anything). What moves with a body between
 * Havok's steps (the fluid's body samples) must use it: at the reported velocity a ball at rest
 * on water would sweep its samples 0.26 mm down through every tick, and its stiff contact
 * answers that as a 120 Hz kick.
 */
export class MovingVelocities {
  private readonly last = new Map<number, { position: Vec3; velocity: Vec3 }>();
  private readonly lead: number;

  /** `gravity` (m/s², magnitude) and `stepSeconds` are the world's (PhysicsWorld's options). */
  constructor(
    gravity: number,
    private readonly stepSeconds: number,
  ) {
    this.lead = havokGravityLead(gravity, stepSeconds);
  }

  /** Body `id`'s moving velocity, given Havok's state after the last step. */
  of(id: number, position: Vec3, velocity: Vec3): Vec3 {
    const before = this.last.get(id);
    this.last.set(id, { position: [...position], velocity: [...velocity] });
    if (!before) return velocity;
    const shown = (position[1] - before.position[1]) / this.stepSeconds - velocity[1];
    const lead = Math.min(this.lead, Math.max(0, shown));
    return [velocity[0], velocity[1] + lead, velocity[2]];
  }
}
