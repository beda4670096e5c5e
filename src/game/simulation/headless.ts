import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { Scene } from '@babylonjs/core/scene';
import type { LevelData } from '../levels/levelSchema';
import type { GameSettings } from '../save/saveData';
import { GameSimulation, type GameSimulationOptions } from './GameSimulation';

/** A simulation on a NullEngine scene: no rendering, for Node tests, tools and replay checks. */
export async function createHeadlessSimulation(
  level: LevelData,
  havok: unknown,
  settings?: Partial<GameSettings>,
  water?: Pick<GameSimulationOptions, 'water' | 'waterQuality' | 'waterBudget' | 'coupling'>,
): Promise<{ sim: GameSimulation; dispose: () => void }> {
  const engine = new NullEngine();
  const scene = new Scene(engine);
  const sim = await GameSimulation.create({ scene, havok, level, settings, ...water });
  return {
    sim,
    dispose: () => {
      sim.dispose();
      scene.dispose();
      engine.dispose();
    },
  };
}
