import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { parseScene, type SceneDescription } from '../../../src/fluid/scene';

export function loadScene(name: string, overrides: Partial<SceneDescription> = {}): SceneDescription {
  const path = fileURLToPath(new URL(`../../../scenes/${name}.json`, import.meta.url));
  return parseScene({ ...JSON.parse(readFileSync(path, 'utf8')), ...overrides });
}
