// Lint and format rules for the page's scripts (assets/*.js), in their current style: ES5
// functions and `var` in an IIFE, four-space indents, single quotes, lines of at most 120
// characters (as ruff's for the Python side). scripts/test.sh runs it beside ruff.
import js from '@eslint/js';
import stylistic from '@stylistic/eslint-plugin';
import globals from 'globals';

export default [
    // Third-party bundles, kept as published (assets/vendor/README.md).
    {ignores: ['assets/vendor/**']},
    {
        files: ['assets/**/*.js'],
        ...js.configs.recommended,
        languageOptions: {
            ecmaVersion: 2022,
            sourceType: 'script',
            globals: {...globals.browser},
        },
        plugins: {'@stylistic': stylistic},
        rules: {
            ...js.configs.recommended.rules,
            'eqeqeq': 'error',
            'strict': ['error', 'function'],
            'no-shadow': 'error',
            '@stylistic/indent': ['error', 4],
            '@stylistic/quotes': ['error', 'single', {avoidEscape: true}],
            '@stylistic/semi': ['error', 'always'],
            '@stylistic/max-len': ['error', {code: 120, ignoreUrls: true}],
            '@stylistic/brace-style': ['error', '1tbs', {allowSingleLine: true}],
            '@stylistic/comma-dangle': ['error', 'always-multiline'],
            '@stylistic/comma-spacing': 'error',
            '@stylistic/key-spacing': 'error',
            '@stylistic/keyword-spacing': 'error',
            '@stylistic/space-infix-ops': 'error',
            '@stylistic/space-before-blocks': 'error',
            '@stylistic/space-before-function-paren': ['error', {anonymous: 'always', named: 'never'}],
            '@stylistic/object-curly-spacing': ['error', 'never'],
            '@stylistic/array-bracket-spacing': ['error', 'never'],
            '@stylistic/no-trailing-spaces': 'error',
            '@stylistic/no-multiple-empty-lines': ['error', {max: 1}],
            '@stylistic/eol-last': 'error',
            '@stylistic/wrap-iife': ['error', 'outside'],
        },
    },
];
