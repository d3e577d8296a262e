// `npm run example -- <name>`: serve examples/ with Vite (examples/vite.config.js) and print the
// address of examples/<name>.html; without a name, the index of every example. Runs until Ctrl-C.
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';

const dir = fileURLToPath(new URL('../examples/', import.meta.url));
const names = fs.readdirSync(dir).filter((f) => f.endsWith('.html') && f !== 'index.html').map((f) => f.slice(0, -5)).sort();
const name = process.argv[2];
if (name !== undefined && !names.includes(name)) {
  console.error(`npm run example -- ${name}: no such example; the examples are ${names.join(', ')}`);
  process.exit(1);
}
const server = await createServer({ configFile: `${dir}vite.config.js` });
await server.listen();
const base = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5174/';
console.log(`\n  ${name ? `example "${name}"` : 'the examples'}: ${base}${name ? `${name}.html` : ''}\n  (Ctrl-C stops the server)\n`);
