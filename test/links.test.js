// Every relative link of the documentation resolves inside the repository: the README, the
// changelog, every page of docs/ and the examples' index. A link's file must exist, and its
// #anchor must be a heading of that file (GitHub's slugs). What the README links to, and what
// the markdown pages the package ships link to, must be in the package (npm pack --dry-run).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, test } from 'vitest';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const DOCS = ['README.md', 'CHANGELOG.md', ...fs.readdirSync(path.join(ROOT, 'docs')).filter((f) => f.endsWith('.md')).map((f) => `docs/${f}`)];

/** Markdown without fenced code blocks and inline code (links there are examples, not links). @param {string} md */
const prose = (md) => md.replace(/^```[\s\S]*?^```/gm, '').replace(/`[^`\n]*`/g, '');

/** Targets of [text](target) and ![alt](target) links, with their line. @param {string} md */
function links(md) {
  /** @type {{target: string, line: number}[]} */ const out = [];
  prose(md).split('\n').forEach((text, i) => {
    for (const m of text.matchAll(/!?\[[^\]]*\]\(([^)\s]+)(?:\s+"[^"]*")?\)/g)) out.push({ target: m[1], line: i + 1 });
  });
  return out;
}

/** GitHub's heading anchors of a markdown file (lower case, punctuation dropped, spaces to -, repeats numbered). @param {string} md */
function anchors(md) {
  const seen = new Map(), out = new Set();
  for (const m of md.replace(/^```[\s\S]*?^```/gm, '').matchAll(/^#{1,6}\s+(.+?)\s*#*\s*$/gm)) {
    const text = m[1].replace(/\[([^\]]*)\]\([^)]*\)/g, '$1');
    const base = text.toLowerCase().replace(/[^\p{L}\p{N}\s_-]/gu, '').trim().replace(/\s/g, '-');
    const n = seen.get(base) ?? 0;
    seen.set(base, n + 1);
    out.add(n ? `${base}-${n}` : base);
  }
  return out;
}

const external = (t) => /^[a-z][a-z0-9+.-]*:/i.test(t);

/** Resolve a relative link of `from`: the repository path of its file and its anchor. */
function resolve(from, target) {
  const [file, anchor] = target.split('#');
  const rel = file ? path.posix.normalize(path.posix.join(path.posix.dirname(from), decodeURI(file))) : from;
  return { rel, anchor: anchor ?? null };
}

/** The files `npm pack` would put in the package. */
function packed() {
  const out = execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], { cwd: ROOT, encoding: 'utf8' });
  return new Set(JSON.parse(out)[0].files.map((f) => f.path));
}

describe('links', () => {
  test('every relative link and anchor in the README, the changelog and docs/ resolves inside the repository', () => {
    /** @type {string[]} */ const bad = [];
    let checked = 0;
    for (const doc of DOCS) {
      for (const { target, line } of links(fs.readFileSync(path.join(ROOT, doc), 'utf8'))) {
        if (external(target)) continue;
        checked++;
        const { rel, anchor } = resolve(doc, target);
        const at = `${doc}:${line} -> ${target}`;
        if (rel.startsWith('..')) { bad.push(`${at}: outside the repository`); continue; }
        if (!fs.existsSync(path.join(ROOT, rel))) { bad.push(`${at}: ${rel} does not exist`); continue; }
        if (anchor !== null && !anchors(fs.readFileSync(path.join(ROOT, rel), 'utf8')).has(anchor)) bad.push(`${at}: no heading #${anchor} in ${rel}`);
      }
    }
    expect(checked).toBeGreaterThan(40);
    expect(bad).toEqual([]);
  });

  test('every link of the examples\' index resolves', () => {
    const html = fs.readFileSync(path.join(ROOT, 'examples/index.html'), 'utf8');
    const targets = [...html.matchAll(/href="([^"]+)"/g)].map((m) => m[1]).filter((t) => !external(t));
    expect(targets.length).toBeGreaterThanOrEqual(5);
    expect(targets.filter((t) => !fs.existsSync(path.join(ROOT, 'examples', t)))).toEqual([]);
  });

  test('the package ships what the README and its shipped pages link to', () => {
    const files = packed();
    for (const f of ['README.md', 'LICENSE', 'CHANGELOG.md', 'package.json', 'dist/webgl-clustered-lights.js', 'dist/reference.js']) expect(files.has(f), f).toBe(true);
    /** @type {string[]} */ const missing = [];
    for (const doc of DOCS.filter((d) => files.has(d))) {
      for (const { target } of links(fs.readFileSync(path.join(ROOT, doc), 'utf8'))) {
        if (external(target)) continue;
        const { rel } = resolve(doc, target);
        if (!files.has(rel)) missing.push(`${doc} -> ${rel}`);
      }
    }
    expect(missing).toEqual([]);
  });

  test('the slugs follow GitHub', () => {
    expect([...anchors('## Skip what a scene doesn\'t need: what each item saves\n### The grid (one definition)\n### `createClusteredLighting(gl, options?)`\n## A\n## A')])
      .toEqual(['skip-what-a-scene-doesnt-need-what-each-item-saves', 'the-grid-one-definition', 'createclusteredlightinggl-options', 'a', 'a-1']);
  });
});
