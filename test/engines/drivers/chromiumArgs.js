// Flags for Debian's Chromium on a machine without a GPU: WebGL2 through ANGLE + SwiftShader,
// no network chatter. Shared by vitest.config.js (browser tests) and the engine suite.
export const chromiumArgs = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-dev-shm-usage'];
