import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { ArcRotateCamera } from '@babylonjs/core/Cameras/arcRotateCamera';
import { Camera } from '@babylonjs/core/Cameras/camera';
import { HemisphericLight } from '@babylonjs/core/Lights/hemisphericLight';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { Matrix, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';
import { Viewport } from '@babylonjs/core/Maths/math.viewport';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { CreateLineSystem } from '@babylonjs/core/Meshes/Builders/linesBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { LinesMesh } from '@babylonjs/core/Meshes/linesMesh';
import type { Vec3 } from '../core/vec';
import { hashString } from '../core/random';
import { SURFACE_COLORS } from '../render/materials/lookCache';
import type { Proxy } from './model/proxyShapes';
// Registers mesh.enableEdgesRendering (its line shader has a WGSL version).
import '@babylonjs/core/Rendering/edgesRenderer';
import type { TargetId } from './model/levelDraft';
import { DEFAULT_CAMERA, TOP_ALPHA, type CameraPose } from './model/cameraPose';

/** How a target is drawn besides its shapes. */
export interface ProxyState {
  selected: boolean;
  error: boolean;
}

/** The ground grid's half size, m. */
const GRID_EXTENT = 60;
/** Straight down, but not exactly (the look-at's up would be undefined): +z up on screen. */
const TOP_BETA = 1e-4;

/** A target's colour: its surface's (stone, wood, …) where it has one, else one of its type's own. */
function tint(type: string, surface: string | undefined): Color3 {
  if (type === 'water') return new Color3(0.2, 0.45, 0.95);
  if (type === 'goal') return new Color3(0.2, 0.9, 0.35);
  if (type === 'spawn') return new Color3(1, 0.6, 0.15);
  const look = surface && (SURFACE_COLORS as Record<string, readonly number[]>)[surface];
  if (look) return new Color3(look[0], look[1], look[2]);
  return Color3.FromHSV(hashString(type) % 360, 0.4, 0.85);
}

/**
 * The editor's own Babylon scene: a grid, light, one camera, and each target drawn from its
 * proxy shapes (proxyShapes.ts), tagged with its TargetId for picking. Only what changed is
 * rebuilt (a target whose value or state differs from the last sync).
 */
export class EditorView {
  readonly scene: Scene;
  readonly camera: ArcRotateCamera;
  private readonly drawn = new Map<string, { signature: string; meshes: (Mesh | LinesMesh)[] }>();
  private readonly materials = new Map<string, StandardMaterial>();
  private grid: LinesMesh | null = null;
  private gridStep = 0;
  /** The top view's height, m (its zoom). */
  private topHeight = DEFAULT_CAMERA.distance;

  constructor(
    private readonly engine: AbstractEngine,
    pose: CameraPose,
  ) {
    this.scene = new Scene(engine);
    this.scene.clearColor = new Color4(0.08, 0.11, 0.16, 1);
    this.camera = new ArcRotateCamera(
      'editorCamera',
      pose.alpha,
      pose.beta,
      pose.distance,
      Vector3.Zero(),
      this.scene,
    );
    this.camera.lowerBetaLimit = TOP_BETA / 2;
    this.camera.upperBetaLimit = Math.PI / 2 - 0.02;
    this.camera.minZ = 0.1;
    this.camera.maxZ = 2000;
    this.scene.activeCamera = this.camera;
    const sky = new HemisphericLight('editorSky', new Vector3(0.2, 1, 0.1), this.scene);
    sky.intensity = 0.75;
    sky.groundColor = new Color3(0.35, 0.35, 0.4);
    const sun = new DirectionalLight('editorSun', new Vector3(-0.4, -1, 0.6), this.scene);
    sun.intensity = 0.5;
    this.setPose(pose);
  }

  setPose(pose: CameraPose): void {
    const c = this.camera;
    c.target = new Vector3(...pose.target);
    if (pose.mode === 'top') {
      c.mode = Camera.ORTHOGRAPHIC_CAMERA;
      c.alpha = TOP_ALPHA;
      c.beta = TOP_BETA;
      c.radius = 200;
    } else {
      c.mode = Camera.PERSPECTIVE_CAMERA;
      c.alpha = pose.alpha;
      c.beta = pose.beta;
      c.radius = pose.distance;
    }
    this.topHeight = pose.distance;
    this.fitOrtho();
  }

  /** The orthographic box from the view's height and the canvas's aspect. */
  private fitOrtho(): void {
    const aspect = this.engine.getRenderWidth() / Math.max(1, this.engine.getRenderHeight());
    const half = this.topHeight / 2;
    this.camera.orthoTop = half;
    this.camera.orthoBottom = -half;
    this.camera.orthoLeft = -half * aspect;
    this.camera.orthoRight = half * aspect;
  }

  /** Grid lines every `step` m on y = 0 (drawn again only when the step changes). */
  showGrid(step: number, visible: boolean): void {
    if (step !== this.gridStep) {
      this.grid?.dispose();
      // Every line at 1 m spacing at most: a finer grid would be a blur at the usual zoom.
      const spacing = Math.max(step, 1);
      const lines: Vector3[][] = [];
      for (let v = -GRID_EXTENT; v <= GRID_EXTENT; v += spacing) {
        lines.push([new Vector3(v, 0, -GRID_EXTENT), new Vector3(v, 0, GRID_EXTENT)]);
        lines.push([new Vector3(-GRID_EXTENT, 0, v), new Vector3(GRID_EXTENT, 0, v)]);
      }
      this.grid = CreateLineSystem('editorGrid', { lines }, this.scene);
      this.grid.color = new Color3(0.35, 0.42, 0.52);
      this.grid.isPickable = false;
      this.gridStep = step;
    }
    this.grid?.setEnabled(visible);
  }

  /** Draws the targets; those whose proxy and state are as last time are left alone. */
  sync(targets: { id: TargetId; type: string; surface?: string; proxy: Proxy; state: ProxyState }[]): void {
    const seen = new Set<string>();
    for (const target of targets) {
      const key = String(target.id);
      seen.add(key);
      const signature = JSON.stringify([target.type, target.surface, target.proxy, target.state]);
      const current = this.drawn.get(key);
      if (current?.signature === signature) continue;
      for (const mesh of current?.meshes ?? []) mesh.dispose();
      this.drawn.set(key, {
        signature,
        meshes: this.build(target, target.proxy, target.state),
      });
    }
    for (const [key, entry] of this.drawn) {
      if (seen.has(key)) continue;
      for (const mesh of entry.meshes) mesh.dispose();
      this.drawn.delete(key);
    }
  }

  private build(
    { id, type, surface }: { id: TargetId; type: string; surface?: string },
    proxy: Proxy,
    state: ProxyState,
  ): (Mesh | LinesMesh)[] {
    const meshes: (Mesh | LinesMesh)[] = [];
    const translucent = type === 'water' || type === 'goal';
    for (const shape of proxy.shapes) {
      const name = `editor-${String(id)}`;
      const [w, h, d] = shape.size;
      const mesh =
        shape.kind === 'box'
          ? CreateBox(name, { width: w, height: h, depth: d }, this.scene)
          : shape.kind === 'cylinder'
            ? CreateCylinder(name, { diameter: w, height: h, tessellation: 24 }, this.scene)
            : CreateSphere(name, { diameter: w, segments: 12 }, this.scene);
      mesh.position.set(...shape.centre);
      mesh.rotation.set(shape.rotation[0], shape.rotation[1], shape.rotation[2]);
      const alpha = shape.ghost ? 0.3 : translucent ? 0.55 : 1;
      mesh.material = this.material(type, surface, alpha, state);
      if (state.selected || state.error) {
        // Outlined: yellow when selected, red where parseLevel finds the level's problem.
        mesh.enableEdgesRendering();
        mesh.edgesWidth = 6;
        mesh.edgesColor = state.error ? new Color4(1, 0.2, 0.2, 1) : new Color4(1, 0.85, 0.25, 1);
      }
      mesh.metadata = { editorTarget: id };
      // Ghosts (a trigger, where a mover goes) are picked with their element all the same.
      mesh.isPickable = true;
      mesh.computeWorldMatrix(true);
      meshes.push(mesh);
    }
    if (proxy.lines.length > 0) {
      const lines = CreateLineSystem(
        `editor-${String(id)}-path`,
        { lines: proxy.lines.map((l) => [new Vector3(...l.from), new Vector3(...l.to)]) },
        this.scene,
      );
      lines.color = state.selected ? new Color3(1, 0.85, 0.3) : new Color3(0.8, 0.8, 0.85);
      lines.isPickable = false;
      meshes.push(lines);
    }
    return meshes;
  }

  private material(
    type: string,
    surface: string | undefined,
    alpha: number,
    state: ProxyState,
  ): StandardMaterial {
    const key = `${type}|${surface}|${alpha}|${state.selected}|${state.error}`;
    let material = this.materials.get(key);
    if (!material) {
      material = new StandardMaterial(`editor-${key}`, this.scene);
      const base = state.error ? new Color3(0.95, 0.15, 0.15) : tint(type, surface);
      material.diffuseColor = base;
      material.specularColor = new Color3(0.05, 0.05, 0.05);
      material.emissiveColor = state.selected ? new Color3(0.35, 0.28, 0.05) : base.scale(0.15);
      material.alpha = alpha;
      this.materials.set(key, material);
    }
    return material;
  }

  /** CSS pixels from the canvas's top left → the coordinates scene.pick takes. */
  private pickCoords(x: number, y: number): [number, number] {
    const canvas = this.engine.getRenderingCanvas();
    const scale = canvas && canvas.clientWidth > 0 ? this.engine.getRenderWidth() / canvas.clientWidth : 1;
    const hardware = this.engine.getHardwareScalingLevel();
    return [x * scale * hardware, y * scale * hardware];
  }

  /** The target drawn under a canvas point (CSS pixels), and where the ray meets it. */
  pick(x: number, y: number): { id: TargetId; point: Vec3 } | null {
    this.fitOrtho();
    const [px, py] = this.pickCoords(x, y);
    const hit = this.scene.pick(
      px,
      py,
      (mesh) => mesh.isPickable && mesh.metadata?.editorTarget !== undefined,
    );
    if (!hit?.hit || !hit.pickedMesh || !hit.pickedPoint) return null;
    const p = hit.pickedPoint;
    return { id: hit.pickedMesh.metadata.editorTarget as TargetId, point: [p.x, p.y, p.z] };
  }

  /** Where the ray through a canvas point meets the plane y = `height` (null: it runs parallel, or away). */
  groundPoint(x: number, y: number, height = 0): Vec3 | null {
    this.fitOrtho();
    const [px, py] = this.pickCoords(x, y);
    const ray = this.scene.createPickingRay(px, py, Matrix.Identity(), this.camera);
    if (Math.abs(ray.direction.y) < 1e-9) return null;
    const t = (height - ray.origin.y) / ray.direction.y;
    if (t < 0) return null;
    const p = ray.origin.add(ray.direction.scale(t));
    return [p.x, p.y, p.z];
  }

  /** A world point on the canvas, CSS pixels from its top left (tests click there). */
  screenPoint(point: Vec3): { x: number; y: number } {
    this.fitOrtho();
    const width = this.engine.getRenderWidth();
    const height = this.engine.getRenderHeight();
    const projected = Vector3.Project(
      new Vector3(...point),
      Matrix.Identity(),
      this.camera.getViewMatrix(true).multiply(this.camera.getProjectionMatrix(true)),
      new Viewport(0, 0, width, height),
    );
    const canvas = this.engine.getRenderingCanvas();
    const scale = canvas && width > 0 ? canvas.clientWidth / width : 1;
    return { x: projected.x * scale, y: projected.y * scale };
  }

  render(): void {
    this.fitOrtho();
    this.scene.render();
  }

  dispose(): void {
    this.scene.dispose();
    this.drawn.clear();
    this.materials.clear();
  }
}
