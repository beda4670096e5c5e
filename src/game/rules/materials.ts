import type { BallMaterialName } from '../levels/ballMaterialNames';

/**
 * The four ball materials as one data table. Densities are physical
 * (kg/m³; water is 1000): paper, wood and rubber float, rock sinks. The feel
 * follows Ballance's values (paper mass 0.2 / wood 1.9 / stone 10, linear
 * damping 1.5 / 0.9 / 0.3 there): the lighter the ball, the stronger its drag.
 *
 * Top speed on flat ground is where push and drag balance: a force F at the
 * centre of a solid sphere rolling without slipping accelerates it at
 * 5/7·F/m, and Havok's linear damping c slows it at about c·v, so
 * v_top ∝ (F/m)/c. Measured in the simulation (tests/unit/physics):
 * paper ≈ 10 m/s, wood and rubber ≈ 8.3 m/s, rock ≈ 5.7 m/s. `maxSpeed`
 * caps the horizontal speed above that (steep downhill runs).
 */
export interface BallMaterial {
  /** kg/m³. */
  density: number;
  /** m. */
  radius: number;
  /** Havok friction (combined with the surface by MINIMUM; surfaces use 1). */
  friction: number;
  /** Havok restitution (combined by MAXIMUM; surfaces use 0). */
  restitution: number;
  /** Havok linear damping, 1/s: also what makes a light ball fall slowly. */
  linearDamping: number;
  /** Havok angular damping, 1/s. */
  angularDamping: number;
  /** N, applied at the centre for a full stick/key deflection. */
  pushForce: number;
  /** Quadratic air drag as an acceleration coefficient, 1/m (a = -k·|v|·v). */
  airDrag: number;
  /** m/s, cap on the horizontal speed. */
  maxSpeed: number;
  look: {
    /** Diffuse colour, linear 0..1. */
    color: [number, number, number];
    specular: number;
  };
}

export const BALL_MATERIALS: Readonly<Record<BallMaterialName, BallMaterial>> = {
  wood: {
    density: 700,
    radius: 0.5,
    friction: 0.8,
    restitution: 0.2,
    linearDamping: 0.9,
    angularDamping: 0.1,
    pushForce: 3000,
    airDrag: 0.004,
    maxSpeed: 9,
    look: { color: [0.62, 0.42, 0.22], specular: 0.15 },
  },
  rock: {
    density: 2600,
    radius: 0.5,
    friction: 0.5,
    restitution: 0.1,
    linearDamping: 0.5,
    angularDamping: 0.1,
    pushForce: 4300,
    airDrag: 0.001,
    maxSpeed: 7,
    look: { color: [0.45, 0.46, 0.48], specular: 0.3 },
  },
  paper: {
    density: 100,
    radius: 0.5,
    friction: 0.5,
    restitution: 0.4,
    linearDamping: 1.5,
    angularDamping: 0.2,
    pushForce: 1000,
    airDrag: 0.03,
    maxSpeed: 12,
    look: { color: [0.93, 0.92, 0.86], specular: 0.05 },
  },
  rubber: {
    density: 900,
    radius: 0.5,
    friction: 1.0,
    restitution: 0.9,
    // Less drag than wood so a bounce keeps its height; the push is scaled down to match wood's top speed.
    linearDamping: 0.5,
    angularDamping: 0.1,
    pushForce: 2270,
    airDrag: 0.004,
    maxSpeed: 9,
    look: { color: [0.75, 0.16, 0.18], specular: 0.5 },
  },
};

export function ballVolume(material: BallMaterial): number {
  return (4 / 3) * Math.PI * material.radius ** 3;
}

export function ballMass(material: BallMaterial): number {
  return material.density * ballVolume(material);
}

/** Moment of inertia of a solid sphere, 2/5·m·r². */
export function ballInertia(material: BallMaterial): number {
  return 0.4 * ballMass(material) * material.radius ** 2;
}
