import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { ParticleSystem } from '@babylonjs/core/Particles/particleSystem';
import { Scene } from '@babylonjs/core/scene';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { BallLook } from '../../../src/render/ballLook';

/** A scene with a ball and its look; `now` drives the burst's wall clock. */
function setUp(reducedMotion = false) {
  const scene = new Scene(new NullEngine());
  const ball = CreateSphere('ball', { diameter: 1 }, scene);
  let now = 1000;
  vi.spyOn(performance, 'now').mockImplementation(() => now);
  const look = new BallLook(scene, ball, 'paper', { reducedMotion, textureSize: 16 });
  return {
    scene,
    ball,
    look,
    advance: (ms: number) => (now += ms),
    shell: () => scene.getMeshByName('ballBurst')!,
    sparks: () => scene.particleSystems.find((p) => p.name === 'ballSparks') as ParticleSystem | undefined,
    material: (name: string) => scene.getMaterialByName(`ball-${name}`) as StandardMaterial,
  };
}

describe('the ball look: a burst on a material switch, and paper dissolving', () => {
  afterEach(() => vi.restoreAllMocks());

  it('a switch wears the new look with a glowing shell that grows and fades, sparks, and the ball glowing', () => {
    const { ball, look, advance, shell, sparks, material } = setUp();
    look.update(1);
    expect(shell().isVisible).toBe(false);
    look.setMaterial('wood', true);
    look.update(1);
    expect(ball.material).toBe(material('wood'));
    expect(sparks()!.manualEmitCount).toBe(40);
    expect(shell().isVisible).toBe(true);
    const early = { scale: shell().scaling.x, alpha: shell().material!.alpha };
    const glow = material('wood').emissiveColor.r;
    expect(glow).toBeGreaterThan(0);
    advance(300); // half the 0.6 s burst
    look.update(1);
    expect(shell().scaling.x).toBeGreaterThan(early.scale);
    expect(shell().material!.alpha).toBeLessThan(early.alpha);
    expect(material('wood').emissiveColor.r).toBeLessThan(glow);
    advance(400); // past its end
    look.update(1);
    expect(shell().isVisible).toBe(false);
    expect(material('wood').emissiveColor.r).toBe(0);
  });

  it('with reduced motion a switch only makes the ball glow: no shell, no sparks', () => {
    const { look, shell, sparks, material } = setUp(true);
    look.setMaterial('rock', true);
    look.update(1);
    expect(sparks()).toBeUndefined();
    expect(shell().isVisible).toBe(false);
    expect(material('rock').emissiveColor.r).toBeGreaterThan(0);
  });

  it("paper's fade-out is a dissolve: an alpha test whose threshold rises as the opacity falls, not a see-through ball", () => {
    const { ball, look, material } = setUp();
    const paper = material('paper');
    for (const opacity of [1, 0.7, 0.3]) {
      look.update(opacity);
      expect(paper.alphaCutOff).toBeCloseTo(1 - opacity, 6);
      // Whole where it stays: the ball is drawn opaque, holes come from the cut-off alone.
      expect(ball.visibility).toBe(1);
      expect(ball.isVisible).toBe(true);
    }
    look.update(0);
    expect(ball.isVisible).toBe(false);
    // Other materials fade by visibility (only paper dissolves).
    look.setMaterial('rubber', false);
    look.update(0.5);
    expect(ball.isVisible).toBe(true);
    expect(ball.visibility).toBe(0.5);
  });
});
