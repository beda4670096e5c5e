import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const noBabylon = {
  patterns: [
    { group: ['@babylonjs/*'], message: 'This layer must stay engine-free (tested in Node, reusable).' },
  ],
};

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
  { files: ['src/fluid/**/*.ts'], rules: { 'no-restricted-imports': ['error', noBabylon] } },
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
