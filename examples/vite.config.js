// The examples' dev server (npm run example -- <name>): the playground's configuration (127.0.0.1,
// the package names aliased to src/ so a page uses only the public API, as an application
// would), served from examples/.
import { fileURLToPath } from 'node:url';
import { mergeConfig } from 'vite';
import playground from '../playground/vite.config.js';

export default mergeConfig(playground, {
  root: fileURLToPath(new URL('.', import.meta.url)),
  cacheDir: fileURLToPath(new URL('../node_modules/.vite-examples', import.meta.url)), // not the playground's: both may run at once
  server: { port: 5174 },
  build: { outDir: fileURLToPath(new URL('../dist-examples', import.meta.url)) },
});
