import { ESLint } from 'eslint';
import { beforeAll, describe, expect, it } from 'vitest';

/**
 * The layer rules of eslint.config.js bite: each snippet is linted as if it were a file at
 * `filePath` (the file need not exist; what it imports must), and a wrong-way import must be
 * reported by the rule that holds it.
 */
let eslint: ESLint;

beforeAll(() => {
  eslint = new ESLint({ cwd: process.cwd() });
});

async function problems(filePath: string, code: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath });
  return result.messages.map((m) => `${m.ruleId ?? 'parse'}: ${m.message}`);
}

const FORBIDDEN: [kind: string, filePath: string, code: string, rule: string][] = [
  [
    'fluid → game',
    'src/fluid/x.ts',
    "import { GAME_WORLD } from '../game/rules/world';\nexport const a = GAME_WORLD;\n",
    'boundaries/dependencies',
  ],
  [
    'physics → game',
    'src/physics/x.ts',
    "import { GAME_WORLD } from '../game/rules/world';\nexport const a = GAME_WORLD;\n",
    'boundaries/dependencies',
  ],
  [
    'physics → fluid',
    'src/physics/x.ts',
    "import { CpuSolver } from '../fluid/cpuSolver';\nexport const a = CpuSolver;\n",
    'boundaries/dependencies',
  ],
  [
    'core → fluid',
    'src/core/x.ts',
    "import { CpuSolver } from '../fluid/cpuSolver';\nexport const a = CpuSolver;\n",
    'boundaries/dependencies',
  ],
  [
    'core → a package',
    'src/core/x.ts',
    "import { z } from 'zod';\nexport const a = z;\n",
    'no-restricted-imports',
  ],
  [
    'levels → rules (the wrong way of levels ← rules)',
    'src/game/levels/x.ts',
    "import { BALL_MATERIALS } from '../rules/materials';\nexport const a = BALL_MATERIALS;\n",
    'boundaries/dependencies',
  ],
  [
    'rules → replay (the wrong way of rules ← replay)',
    'src/game/rules/x.ts',
    "import { ReplayPlayer } from '../replay/replayFormat';\nexport const a = ReplayPlayer;\n",
    'boundaries/dependencies',
  ],
  [
    'replay → save (the wrong way of replay ← save)',
    'src/game/replay/x.ts',
    "import { DEFAULT_SETTINGS } from '../save/saveData';\nexport const a = DEFAULT_SETTINGS;\n",
    'boundaries/dependencies',
  ],
  [
    'save → input',
    'src/game/save/x.ts',
    "import { PlayerInput } from '../../input/playerInput';\nexport const a = PlayerInput;\n",
    'boundaries/dependencies',
  ],
  [
    'render → game/simulation',
    'src/render/x.ts',
    "import { GameSimulation } from '../game/simulation/GameSimulation';\nexport const a = GameSimulation;\n",
    'boundaries/dependencies',
  ],
  [
    'render → game/simulation, type only',
    'src/render/x.ts',
    "import type { GameSnapshot } from '../game/simulation/GameSimulation';\nexport type A = GameSnapshot;\n",
    'boundaries/dependencies',
  ],
  [
    'editor → game/simulation (the editor draws its own proxies)',
    'src/editor/x.ts',
    "import { GameSimulation } from '../game/simulation/GameSimulation';\nexport const a = GameSimulation;\n",
    'boundaries/dependencies',
  ],
  [
    'render → editor (app imports the editor, nothing below it does)',
    'src/render/x.ts',
    "import { LevelEditor } from '../editor/levelEditor';\nexport const a = LevelEditor;\n",
    'boundaries/dependencies',
  ],
  [
    'Babylon in the editor model',
    'src/editor/model/x.ts',
    "import { Vector3 } from '@babylonjs/core/Maths/math.vector';\nexport const a = Vector3;\n",
    'no-restricted-imports',
  ],
  [
    'tools → tests',
    'tools/bench/x.ts',
    "import { poolLevel } from '../../tests/unit/water/pools';\nexport const a = poolLevel;\n",
    'boundaries/dependencies',
  ],
  [
    'testing → tests',
    'testing/x.ts',
    "import { poolLevel } from '../tests/unit/water/pools';\nexport const a = poolLevel;\n",
    'boundaries/dependencies',
  ],
  [
    'Babylon in fluid',
    'src/fluid/x.ts',
    "import { Vector3 } from '@babylonjs/core/Maths/math.vector';\nexport const a = Vector3;\n",
    'no-restricted-imports',
  ],
  [
    'Babylon in the game rules',
    'src/game/rules/x.ts',
    "import { Vector3 } from '@babylonjs/core/Maths/math.vector';\nexport const a = Vector3;\n",
    'no-restricted-imports',
  ],
];

const ALLOWED: [kind: string, filePath: string, code: string][] = [
  [
    'fluid → core',
    'src/fluid/x.ts',
    "import { GRAVITY } from '../core/constants';\nexport const a = GRAVITY;\n",
  ],
  ['physics → core', 'src/physics/x.ts', "import type { Vec3 } from '../core/vec';\nexport type A = Vec3;\n"],
  [
    'rules → levels',
    'src/game/rules/x.ts',
    "import { parseLevel } from '../levels/parseLevel';\nexport const a = parseLevel;\n",
  ],
  [
    'save → replay',
    'src/game/save/x.ts',
    "import { ghostTrackSchema } from '../replay/ghost';\nexport const a = ghostTrackSchema;\n",
  ],
  [
    'render → game/levels',
    'src/render/x.ts',
    "import type { LevelData } from '../game/levels/levelSchema';\nexport type A = LevelData;\n",
  ],
  [
    'editor → game/levels',
    'src/editor/x.ts',
    "import { parseLevel } from '../game/levels/parseLevel';\nexport const a = parseLevel;\n",
  ],
  [
    'app → editor',
    'src/app/x.ts',
    "import { LevelEditor } from '../editor/levelEditor';\nexport const a = LevelEditor;\n",
  ],
  [
    'tools → testing',
    'tools/bench/x.ts',
    "import { CHROMIUM_ARGS } from '../../testing/chromium';\nexport const a = CHROMIUM_ARGS;\n",
  ],
  [
    'tests → tools',
    'tests/unit/x.test.ts',
    "import { playReplay } from '../../tools/replays/playRoute';\nexport const a = playReplay;\n",
  ],
];

describe('the layer rules', () => {
  it.each(FORBIDDEN)('report %s', async (_kind, filePath, code, rule) => {
    const found = await problems(filePath, code);
    expect(found, found.join('\n')).toHaveLength(1);
    expect(found[0].startsWith(`${rule}: `), found[0]).toBe(true);
  });

  it.each(ALLOWED)('allow %s', async (_kind, filePath, code) => {
    expect(await problems(filePath, code)).toEqual([]);
  });
});
