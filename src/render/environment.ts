import type { Scene } from '@babylonjs/core/scene';
import { HemisphericLight } from '@babylonjs/core/Lights/hemisphericLight';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';

/** Sky and light colours at a few hours of the day; in between they are blended. */
const KEYS: { hour: number; sky: Color3; sun: Color3; ambient: number }[] = [
  { hour: 0, sky: new Color3(0.05, 0.07, 0.16), sun: new Color3(0.4, 0.45, 0.7), ambient: 0.35 },
  { hour: 6, sky: new Color3(0.95, 0.62, 0.45), sun: new Color3(1, 0.75, 0.55), ambient: 0.5 },
  { hour: 10, sky: new Color3(0.55, 0.74, 0.95), sun: new Color3(1, 0.96, 0.9), ambient: 0.65 },
  { hour: 15, sky: new Color3(0.5, 0.7, 0.93), sun: new Color3(1, 0.95, 0.85), ambient: 0.65 },
  { hour: 19, sky: new Color3(0.92, 0.5, 0.35), sun: new Color3(1, 0.6, 0.4), ambient: 0.5 },
  { hour: 24, sky: new Color3(0.05, 0.07, 0.16), sun: new Color3(0.4, 0.45, 0.7), ambient: 0.35 },
];

function sample(hour: number): { sky: Color3; sun: Color3; ambient: number } {
  const h = ((hour % 24) + 24) % 24;
  let i = 0;
  while (i < KEYS.length - 2 && KEYS[i + 1].hour <= h) i++;
  const a = KEYS[i];
  const b = KEYS[i + 1];
  const t = (h - a.hour) / (b.hour - a.hour);
  return {
    sky: Color3.Lerp(a.sky, b.sky, t),
    sun: Color3.Lerp(a.sun, b.sun, t),
    ambient: a.ambient + (b.ambient - a.ambient) * t,
  };
}

/**
 * Sky colour, a sky light and a sun placed by the level's time of day
 * (the game spans one day, from the first level to the last).
 */
export function createEnvironment(scene: Scene, timeOfDay: number): { sun: DirectionalLight } {
  const look = sample(timeOfDay);
  scene.clearColor = new Color4(look.sky.r, look.sky.g, look.sky.b, 1);
  scene.ambientColor = new Color3(0.25, 0.25, 0.3);
  scene.fogMode = 2; // Scene.FOGMODE_EXP2 (imported as a number to keep the scene module out)
  scene.fogDensity = 0.006;
  scene.fogColor = look.sky;

  const sky = new HemisphericLight('skyLight', new Vector3(0.2, 1, 0.1), scene);
  sky.intensity = look.ambient;
  sky.groundColor = new Color3(0.25, 0.22, 0.2);

  // The sun moves east to west over the day; it stays a little above the horizon at night (moonlight).
  const angle = ((timeOfDay - 6) / 12) * Math.PI;
  const elevation = Math.max(0.25, Math.sin(angle));
  const sun = new DirectionalLight('sun', new Vector3(-Math.cos(angle), -elevation, 0.4).normalize(), scene);
  sun.diffuse = look.sun;
  sun.intensity = 0.9;
  return { sun };
}
