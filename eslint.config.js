import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import boundaries from 'eslint-plugin-boundaries';

const noBabylon = {
  patterns: [
    { group: ['@babylonjs/*'], message: 'This layer must stay engine-free (tested in Node, reusable).' },
  ],
};

/**
 * The layers (ARCHITECTURE.md): each element and the elements it may import. An import of our own
 * code that no entry allows fails lint (eslint-plugin-boundaries); packages are not checked here.
 * Everything may import core, and each element may import itself.
 */
const GAME_PURE = ['levels', 'rules', 'replay', 'save'];
const SRC = [
  'core',
  'fluid',
  'physics',
  ...GAME_PURE,
  'water',
  'simulation',
  'input',
  'render',
  'audio',
  'ui',
  'editor',
  'app',
  'fluidCheck',
];
const LAYERS = {
  core: [],
  fluid: [],
  physics: [],
  // The pure game folders, one way: levels ← rules ← replay ← save.
  levels: [],
  rules: ['levels'],
  replay: ['levels', 'rules'],
  save: ['levels', 'rules', 'replay'],
  water: ['fluid', ...GAME_PURE],
  // The entities build their meshes with render's material cache (render/materials/lookCache).
  simulation: ['fluid', 'physics', ...GAME_PURE, 'water', 'render'],
  input: ['save'],
  // Never simulation (nor the app above it).
  render: ['fluid', ...GAME_PURE, 'water'],
  audio: [...GAME_PURE],
  ui: [...GAME_PURE, 'input'],
  // The level editor: the schema (levels), its own view (Babylon, render's helpers), menus (ui), keys.
  editor: [...GAME_PURE, 'render', 'ui', 'input'],
  fluidCheck: ['fluid'],
  app: SRC.filter((e) => e !== 'app'),
  main: [...SRC],
  // Helpers shared by tools/ and tests/; neither owns them.
  testing: [...SRC],
  // Tools never import tests/; tests may import tools (they test the replay player, the drag experiment).
  tools: [...SRC, 'testing'],
  tests: [...SRC, 'main', 'testing', 'tools'],
  scripts: [],
};

const ELEMENTS = [
  ...['core', 'fluid', 'physics', 'input', 'render', 'audio', 'ui', 'editor', 'app', 'fluidCheck'].map(
    (type) => ({
      type,
      pattern: `src/${type}`,
    }),
  ),
  { type: 'levels', pattern: 'src/game/levels' },
  { type: 'rules', pattern: 'src/game/rules' },
  { type: 'replay', pattern: 'src/game/replay' },
  { type: 'save', pattern: 'src/game/save' },
  { type: 'water', pattern: 'src/game/water' },
  { type: 'simulation', pattern: 'src/game/simulation' },
  { type: 'testing', pattern: 'testing' },
  { type: 'tools', pattern: 'tools' },
  { type: 'tests', pattern: 'tests' },
  { type: 'scripts', pattern: 'scripts' },
  // Last: what is left in src/ is main.ts, the page's entry.
  { type: 'main', pattern: 'src' },
].map((element) => ({ partialMatch: false, ...element }));

export default tseslint.config(
  {
    ignores: [
      'dist-test/**',
      'dist-bench/**',
      'dist/**',
      'node_modules/**',
      'test-results/**',
      'bench-results/**',
      // AssemblyScript (its own types: f32, v128, load<T>), compiled by scripts/build-wasm.mjs, and its output.
      'src/fluid/wasm/assembly/**',
      'src/fluid/wasm/generated/**',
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
  {
    files: ['src/**', 'tools/**', 'tests/**', 'testing/**', 'scripts/**'],
    plugins: { boundaries },
    settings: {
      'import/resolver': { node: { extensions: ['.ts', '.js', '.mjs', '.json'] } },
      'boundaries/elements': ELEMENTS,
    },
    rules: {
      'boundaries/dependencies': [
        'error',
        {
          default: 'disallow',
          policies: Object.entries(LAYERS).map(([from, to]) => ({
            from: { element: { type: from } },
            allow: { to: { element: { types: [from, 'core', ...to] } } },
          })),
        },
      ],
      'boundaries/no-unknown-files': 'error',
    },
  },
  // The pure folders import nothing from Babylon (ARCHITECTURE.md); core imports no package at all.
  {
    files: [
      'src/fluid/**/*.ts',
      'src/game/rules/**/*.ts',
      'src/game/levels/**/*.ts',
      'src/game/save/**/*.ts',
      'src/game/replay/**/*.ts',
      'src/game/water/**/*.ts',
      // The editor's model (schema → panel, edits, undo, files, links): no view.
      'src/editor/model/**/*.ts',
    ],
    rules: { 'no-restricted-imports': ['error', noBabylon] },
  },
  {
    files: ['src/core/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [{ regex: '^[^.]', message: 'core is the bottom of the tree: it imports no package.' }] },
      ],
      'no-restricted-globals': [
        'error',
        ...['window', 'document', 'navigator', 'localStorage'].map((name) => ({
          name,
          message: 'core runs anywhere: no DOM.',
        })),
      ],
    },
  },
);
