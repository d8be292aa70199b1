// The page's JavaScript is code too: `cargo xtask test` lints web/ (and these tests) with this
// config from the repository root and fails on any finding. `no-shadow` is the rule that would
// have caught the local `scene` that made Step and Reset act on the hidden tab.
import js from '@eslint/js';
import globals from 'globals';

const rules = {
  'no-shadow': ['error', { builtinGlobals: false, hoist: 'all' }],
  'no-undef': 'error',
  'no-unused-vars': ['error', { argsIgnorePattern: '^_', caughtErrors: 'none' }],
  eqeqeq: ['error', 'always'],
  'prefer-const': 'error',
  'no-var': 'error',
};

export default [
  { ignores: ['web/pkg/**', 'web/pkg-on-demand/**', 'dist/**', '**/node_modules/**', 'target/**', 'artifacts/**'] },
  js.configs.recommended,
  {
    files: ['web/**/*.js'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.browser } },
    rules,
  },
  {
    files: ['tests/browser/**/*.mjs'],
    languageOptions: { ecmaVersion: 2022, sourceType: 'module', globals: { ...globals.node, ...globals.browser } },
    rules,
  },
];
