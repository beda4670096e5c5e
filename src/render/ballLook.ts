import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { Texture } from '@babylonjs/core/Materials/Textures/texture';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Material } from '@babylonjs/core/Materials/material';
import { ParticleSystem } from '@babylonjs/core/Particles/particleSystem';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { BALL_MATERIALS } from '../game/rules';
import { ballTexture } from './materials/textures';
import { cachedPixels, rgbaTexture } from './materials/rawTextures';
import type { BallMaterialName } from '../game/levels/ballMaterialNames';

const BURST_SECONDS = 0.6;
const KINDS: BallMaterialName[] = ['wood', 'rock', 'paper', 'rubber'];
const BUMP: Record<BallMaterialName, number> = { wood: 2, rock: 5, paper: 1, rubber: 1 };

export interface BallLookOptions {
  /** No expanding shell or sparks on a switch: the ball only glows for a moment. */
  reducedMotion?: boolean;
  textureSize?: number;
}

/** A soft round dot for the sparks (alpha falls off from the centre), made on the CPU. */
function sparkPixels(size: number): Uint8Array {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const r = Math.hypot((x + 0.5) / size - 0.5, (y + 0.5) / size - 0.5) * 2;
      const i = (y * size + x) * 4;
      data[i] = data[i + 1] = data[i + 2] = 255;
      data[i + 3] = Math.round(255 * Math.max(0, 1 - r) ** 2);
    }
  }
  return data;
}

/**
 * What the player sees of the ball beyond its shape: a procedural look per material (wood grain,
 * speckled rock, fibrous paper, banded rubber), a burst when the material changes (a glowing
 * shell and sparks, or only a glow with reduced motion) and paper's dissolve: an alpha test
 * against an evenly spread noise, the threshold rising as the simulation's opacity falls.
 * Purely visual: nothing here touches physics, so replays are unaffected.
 */
export class BallLook {
  private readonly shell: Mesh;
  private readonly shellMaterial: StandardMaterial;
  private readonly looks = new Map<BallMaterialName, StandardMaterial>();
  private readonly textures: Texture[] = [];
  private readonly sparks: ParticleSystem | null;
  private readonly reducedMotion: boolean;
  private current: BallMaterialName;
  /** performance.now() when the last burst began: wall time, so it also fades in test mode. */
  private burstStart = -Infinity;

  constructor(
    scene: Scene,
    private readonly ball: Mesh,
    material: BallMaterialName,
    options: BallLookOptions = {},
  ) {
    this.reducedMotion = options.reducedMotion ?? false;
    const size = options.textureSize ?? 256;
    for (const kind of KINDS) this.looks.set(kind, this.makeLook(scene, kind, size));
    this.shellMaterial = new StandardMaterial('ballBurst', scene);
    this.shellMaterial.disableLighting = true;
    this.shellMaterial.alpha = 0;
    this.shell = CreateSphere('ballBurst', { diameter: 1, segments: 16 }, scene);
    this.shell.material = this.shellMaterial;
    this.shell.isPickable = false;
    this.shell.isVisible = false;
    this.sparks = this.reducedMotion ? null : this.makeSparks(scene);
    this.current = material;
    this.setMaterial(material, false);
  }

  private makeLook(scene: Scene, kind: BallMaterialName, size: number): StandardMaterial {
    const { color, specular } = BALL_MATERIALS[kind].look;
    const { pixels, normals } = cachedPixels(
      `ball|${kind}|${size}`,
      () => ballTexture(kind, size, color),
      BUMP[kind],
    );
    const albedo = rgbaTexture(scene, pixels.albedo, size, `ball-${kind}`);
    const bump = rgbaTexture(scene, normals, size, `ball-${kind}-normal`);
    this.textures.push(albedo, bump);
    const look = new StandardMaterial(`ball-${kind}`, scene);
    look.diffuseTexture = albedo;
    look.bumpTexture = bump;
    look.specularColor = new Color3(specular, specular, specular);
    look.specularPower = kind === 'rubber' ? 32 : 64;
    if (kind === 'paper') {
      albedo.hasAlpha = true;
      look.useAlphaFromDiffuseTexture = true;
      look.transparencyMode = Material.MATERIAL_ALPHATEST;
      look.alphaCutOff = 0;
      look.backFaceCulling = false; // through the holes, the inside of the sheet shows
    }
    return look;
  }

  private makeSparks(scene: Scene): ParticleSystem {
    const sparks = new ParticleSystem('ballSparks', 60, scene);
    const texture = rgbaTexture(scene, sparkPixels(32), 32, 'spark');
    this.textures.push(texture);
    sparks.particleTexture = texture;
    sparks.emitter = Vector3.Zero();
    sparks.createSphereEmitter(0.5, 0);
    sparks.minSize = 0.06;
    sparks.maxSize = 0.16;
    sparks.minLifeTime = 0.3;
    sparks.maxLifeTime = 0.6;
    sparks.minEmitPower = 2;
    sparks.maxEmitPower = 4;
    sparks.gravity = new Vector3(0, -4, 0);
    sparks.blendMode = ParticleSystem.BLENDMODE_ADD;
    sparks.emitRate = 0;
    sparks.manualEmitCount = 0;
    sparks.updateSpeed = 1 / 60;
    sparks.start();
    return sparks;
  }

  /** The look the ball wears now (tests). */
  get materialName(): BallMaterialName {
    return this.current;
  }

  setMaterial(material: BallMaterialName, animate: boolean): void {
    this.current = material;
    const [r, g, b] = BALL_MATERIALS[material].look.color;
    const bright = new Color3(Math.min(1, r + 0.3), Math.min(1, g + 0.3), Math.min(1, b + 0.3));
    this.shellMaterial.emissiveColor = bright;
    this.ball.material = this.looks.get(material) ?? null;
    if (!animate) return;
    this.burstStart = performance.now();
    if (this.sparks) {
      this.sparks.color1 = new Color4(bright.r, bright.g, bright.b, 1);
      this.sparks.color2 = new Color4(1, 1, 1, 1);
      this.sparks.colorDead = new Color4(bright.r, bright.g, bright.b, 0);
      (this.sparks.emitter as Vector3).copyFrom(this.ball.getAbsolutePosition());
      this.sparks.manualEmitCount = 40;
    }
  }

  /** A material worn instead of every look (the camera tests' flat magenta); null: the looks. */
  override: StandardMaterial | null = null;

  /** `opacity` is the simulation's (1, or falling to 0 while paper dissolves). */
  update(opacity: number): void {
    if (this.override) {
      this.ball.material = this.override;
      this.ball.visibility = opacity;
      return;
    }
    const look = this.looks.get(this.current);
    // The simulation sets its own flat material on a switch or respawn: wear ours again.
    if (look && this.ball.material !== look) this.ball.material = look;
    if (this.current === 'paper' && look) {
      this.ball.visibility = 1;
      look.alphaCutOff = Math.min(1, Math.max(0, 1 - opacity));
      this.ball.isVisible = opacity > 0;
    } else {
      // Also after a dissolve: paper dies hidden, and the ball may come back as another material.
      this.ball.isVisible = opacity > 0;
      this.ball.visibility = opacity;
    }
    const t = (performance.now() - this.burstStart) / 1000 / BURST_SECONDS; // 0 → 1 over the burst
    const bursting = t >= 0 && t < 1;
    // The ball itself glows for the burst (the only cue left with reduced motion).
    if (look && bursting) this.shellMaterial.emissiveColor.scaleToRef(0.8 * (1 - t), look.emissiveColor);
    else if (look) look.emissiveColor.set(0, 0, 0);
    this.shell.isVisible = bursting && !this.reducedMotion;
    if (!this.shell.isVisible) return;
    const radius = this.ball.getBoundingInfo().boundingSphere.radius || 0.5;
    this.shell.position.copyFrom(this.ball.getAbsolutePosition());
    this.shell.scaling.setAll(radius * 2 * (1 + 1.5 * t));
    this.shellMaterial.alpha = 0.6 * (1 - t);
  }

  dispose(): void {
    this.sparks?.dispose();
    this.shell.dispose();
    this.shellMaterial.dispose();
    for (const look of this.looks.values()) look.dispose();
    for (const texture of this.textures) texture.dispose();
  }
}
