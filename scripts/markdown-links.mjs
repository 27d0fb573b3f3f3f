// What a Markdown page points at: the files its links and pictures name, and the paths it
// names in code spans. scripts/build-wasm.sh ships the README's linked files inside the
// npm package with these; tests/wasm/package.test.mjs checks the packed package with them.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { posix } from 'node:path';

const FENCED = /^ {0,3}(`{3,}|~{3,})[^\n]*\n[\s\S]*?^ {0,3}\1[^\n]*$/gm;
const FILE = /\.(md|png|svg|jpe?g|gif|webp|html?|css|m?js|ts|rs|toml|json|lock|sh|wasm|txt|ya?ml)$/i;

/**
 * Every link and picture target outside code (in code they are not links), in order:
 * inline `[text](target)` and `![alt](target "title")`, reference definitions
 * `[ref]: target`, and HTML `src` and `href` attributes.
 */
export function linkTargets(markdown) {
  const text = markdown.replace(FENCED, '').replace(/`+[^`\n]*`+/g, '');
  const targets = [];
  for (const [, t] of text.matchAll(/\]\(\s*<?([^\s)>]+)>?(?:\s+(?:"[^"]*"|'[^']*'))?\s*\)/g)) targets.push(t);
  for (const [, t] of text.matchAll(/^ {0,3}\[[^\]\n]+\]:\s*<?([^\s>]+)>?/gm)) targets.push(t);
  for (const [, , t] of text.matchAll(/\b(src|href)\s*=\s*["']([^"']+)["']/gi)) targets.push(t);
  return targets;
}

/** Whether a target is elsewhere: a URL with a scheme (`https:`, `mailto:`) or a host (`//host`). */
export function isExternal(target) {
  return /^[a-z][a-z0-9+.-]*:/i.test(target) || target.startsWith('//');
}

/** Whether a target names a file (not a URL elsewhere, not only an `#anchor` on the page). */
export function isFile(target) {
  return !isExternal(target) && !target.startsWith('#');
}

/**
 * The file a target on page `page` names, as a path from the tree's root (both in `/`
 * form): relative to the page's folder, without `#fragment` or `?query`, decoded; `null`
 * if it leaves the tree (`../`) or starts at its root (`/`), which no copy of it resolves.
 */
export function resolveTarget(page, target) {
  const path = decodeURIComponent(target.replace(/[#?].*$/, ''));
  if (path.startsWith('/')) return null;
  const file = posix.normalize(posix.join(posix.dirname(page), path));
  return file === '..' || file.startsWith('../') ? null : file;
}

/**
 * The files page `page` of the tree at `root` ships with: the page, then every file its
 * links and pictures name (at the same paths), and what the linked Markdown pages name in
 * turn. The tree's `own` files (built, not copied) are left out. Throws for a link out of
 * the tree or to something that is not a file there.
 */
export function shippedFiles(root, page, own = []) {
  const shipped = [page];
  for (let i = 0; i < shipped.length; i++) {
    if (!shipped[i].endsWith('.md')) continue;
    for (const target of linkTargets(readFileSync(posix.join(root, shipped[i]), 'utf8')).filter(isFile)) {
      const file = resolveTarget(shipped[i], target);
      if (own.includes(file) || shipped.includes(file)) continue;
      const where = file && posix.join(root, file);
      if (!where || !existsSync(where) || !statSync(where).isFile()) {
        throw new Error(`${shipped[i]} links to ${target}, which is not a file under ${root}`);
      }
      shipped.push(file);
    }
  }
  return shipped;
}

/**
 * The paths named in inline code spans outside fenced blocks: a span that is one path of
 * plain names (`docs/performance.md`, `web/`, `kiretsu.d.ts`) with a folder or a file's
 * extension, so that `Symbol.dispose` or `kiretsu::render` is no path.
 */
export function namedPaths(markdown) {
  const paths = [];
  for (const [, span] of markdown.replace(FENCED, '').matchAll(/(?<!`)`([^`\n]+)`(?!`)/g)) {
    if (/^[\w-]+(?:[./][\w-]+)*\/?$/.test(span) && (span.includes('/') || FILE.test(span))) paths.push(span);
  }
  return paths;
}
