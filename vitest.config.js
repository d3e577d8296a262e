// Test projects, run by `npm test` (scripts/test.mjs) one after the other (sequence.groupOrder):
//   0 "node": *.test.js (math, reference, preprocessor, validation) in Node;
//   1 "chromium": *.browser.test.js in Debian's Chromium (WebGL2 through SwiftShader), headless,
//     through vitest browser mode, one file at a time;
//   2 "engines": test/engines/*.engine.test.js in Node, which drives Chromium, Firefox ESR and
//     WebKitGTK itself (Playwright / selenium-webdriver) over one shared page and scene suite.
// Nothing overlaps: the machines have 2 cores and software rendering is CPU-bound.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';
import { playwright } from '@vitest/browser-playwright';
import { chromiumArgs } from './test/engines/drivers/chromiumArgs.js';

export { chromiumArgs };
const chromiumPath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
// The package name resolves to the built dist/, as an application's bundler would see it.
const dist = (/** @type {string} */ f) => fileURLToPath(new URL(`./dist/${f}`, import.meta.url));
const published = { alias: [
  { find: /^webgl-clustered-lights$/, replacement: dist('webgl-clustered-lights.js') },
  { find: /^webgl-clustered-lights\/reference$/, replacement: dist('reference.js') },
  { find: /^webgl-clustered-lights\/three$/, replacement: dist('three.js') },
] };

export default defineConfig({
  test: {
    projects: [
      { test: { name: 'node', include: ['test/**/*.test.js'], exclude: ['test/**/*.browser.test.js', 'test/engines/**'], environment: 'node' } },
      {
        resolve: published,
        test: {
          name: 'chromium',
          include: ['test/**/*.browser.test.js'],
          setupFiles: ['test/setup.browser.js'],
          testTimeout: 300_000,
          hookTimeout: 120_000,
          fileParallelism: false,
          sequence: { groupOrder: 1 },
          browser: {
            enabled: true,
            headless: true,
            screenshotFailures: false,
            instances: [{ browser: 'chromium', provider: playwright({ launchOptions: { executablePath: chromiumPath, args: chromiumArgs } }) }],
          },
        },
      },
      {
        resolve: published,
        test: {
          name: 'engines',
          include: ['test/engines/**/*.engine.test.js'],
          environment: 'node',
          testTimeout: 300_000,
          hookTimeout: 180_000,
          fileParallelism: false,
          sequence: { groupOrder: 2 },
        },
      },
    ],
  },
});
