import { readFileSync } from 'node:fs';
import { totalmem } from 'node:os';
import { parseScene, SceneError, type SceneDescription } from '../../src/fluid/scene';
import { UsageError } from '../cli';

/** Reads and validates a scene file; every failure becomes a UsageError naming the file, the field and the reason. */
export function loadSceneFile(file: string): SceneDescription {
  let text: string;
  try {
    text = readFileSync(file, 'utf8');
  } catch (e) {
    throw new UsageError(
      `${file}: cannot read the file: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}`,
    );
  }
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    throw new UsageError(`${file}: not valid JSON: ${(e as Error).message}`);
  }
  try {
    return parseScene(json);
  } catch (e) {
    if (e instanceof SceneError) throw new UsageError(`${file}: ${e.message}`);
    throw e;
  }
}

/** Half the machine's memory: the most the particles may take before a scene is refused. */
export function memoryBudgetBytes(): number {
  return Math.floor(totalmem() / 2);
}
