// Test projects: "node" runs *.test.js (math, reference, preprocessor, validation) in Node;
// "chromium" runs *.browser.test.js in Debian's Chromium (WebGL2 through SwiftShader), headless.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';
import { playwright } from '@vitest/browser-playwright';

export const chromiumArgs = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-dev-shm-usage'];
const chromiumPath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';

export default defineConfig({
  test: {
    projects: [
      { test: { name: 'node', include: ['test/**/*.test.js'], exclude: ['test/**/*.browser.test.js'], environment: 'node' } },
      {
        // The package name resolves to the built dist/, as an application's bundler would see it.
        resolve: { alias: { 'webgl-clustered-lights': fileURLToPath(new URL('./dist/webgl-clustered-lights.js', import.meta.url)) } },
        test: {
          name: 'chromium',
          include: ['test/**/*.browser.test.js'],
          setupFiles: ['test/setup.browser.js'],
          testTimeout: 300_000,
          hookTimeout: 120_000,
          fileParallelism: false,
          browser: {
            enabled: true,
            headless: true,
            screenshotFailures: false,
            instances: [{ browser: 'chromium', provider: playwright({ launchOptions: { executablePath: chromiumPath, args: chromiumArgs } }) }],
          },
        },
      },
    ],
  },
});
