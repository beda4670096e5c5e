import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const noBabylon = {
  patterns: [
    { group: ['@babylonjs/*'], message: 'This layer must stay engine-free (tested in Node, reusable).' },
  ],
};

/** The folders above physics/ in the layering (ARCHITECTURE.md). */
const ABOVE_PHYSICS = ['game', 'render', 'audio', 'ui', 'input', 'app', 'fluidCheck'];

/** `base`'s restrictions plus "no import from these src/ folders". */
function layer(base, folders) {
  return {
    patterns: [
      ...base.patterns,
      ...folders.map((folder) => ({
        group: [`**/${folder}/**`, `**/${folder}`],
        message: `A lower layer must not import src/${folder}: pass what it needs in instead.`,
      })),
    ],
  };
}

export default tseslint.config(
  {
    ignores: [
      'dist-test/**',
      'dist-bench/**',
      'dist/**',
      'node_modules/**',
      'test-results/**',
      'bench-results/**',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      'no-eval': 'error',
      'no-implied-eval': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  // The fluid engine and the game rules import nothing from Babylon (ARCHITECTURE.md).
  // The layers point one way: fluid ← physics ← game ← render/audio/ui ← app.
  {
    files: ['src/fluid/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', layer(noBabylon, ['physics', ...ABOVE_PHYSICS])] },
  },
  {
    files: ['src/physics/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', layer({ patterns: [] }, ABOVE_PHYSICS)] },
  },
  {
    files: [
      'src/game/rules/**/*.ts',
      'src/game/levels/**/*.ts',
      'src/game/save/**/*.ts',
      'src/game/replay/**/*.ts',
      'src/game/water/**/*.ts',
    ],
    rules: { 'no-restricted-imports': ['error', noBabylon] },
  },
);
