// Jest runs the suites as native ES modules (node --experimental-vm-modules, see scripts/test.mjs).
export default {
  testEnvironment: 'node',
  testMatch: ['<rootDir>/tests/js/**/*.test.js', '<rootDir>/tests/web/**/*.test.js'],
  transform: {},
  testTimeout: 120000,
};
