// Called by scripts/build-wasm.sh after each wasm-pack build, from the repository's root,
// as `node scripts/package/entries.mjs DIR ENTRY`: the build in DIR (pkg/, pkg/core/) is
// the package's subpath ENTRY (`kiretsu`, `kiretsu/core`). Turns DIR's wasm-bindgen glue
// (kiretsu.js) into kiretsu-glue.js, which every entry point shares and which knows no
// place to load the .wasm from; writes the entry points, each of which does; and makes
// the declarations type-check without the `dom` lib or skipLibCheck.
//   kiretsu.js                                 browsers, bundlers that copy kiretsu_bg.wasm: fetches it
//   kiretsu-node.js / .cjs / .d.ts / .d.cts    Node (ESM and CommonJS): reads the file
//   kiretsu-inline.js / .d.ts                  the .wasm inlined as base64 (kiretsu-wasm-base64.js)
//   kiretsu-load.js                            what they share
//   kiretsu-build-pattern.js, kiretsu-worker.js  buildPattern (browsers' entry): a pattern built in a Web Worker
import fs from 'node:fs';
import { build } from 'esbuild';

const here = 'scripts/package';
const [dir, entry] = process.argv.slice(2);
if (dir === undefined || !/^kiretsu(\/\w+)?$/.test(entry ?? '')) {
  throw new Error('usage: node scripts/package/entries.mjs DIR ENTRY (kiretsu or kiretsu/SUBPATH)');
}
const read = (f) => fs.readFileSync(f, 'utf8');
const write = (f, text) => fs.writeFileSync(`${dir}/${f}`, text);
/** A file of ours whose messages name the inlined entry, naming this build's. */
const ours = (f) => read(`${here}/${f}`).replaceAll("'kiretsu/inline'", `'${entry}/inline'`);
const fail = (why) => {
  throw new Error(`scripts/package/entries.mjs: ${why}; the wasm-bindgen output no longer looks as expected`);
};

// ---- The glue. Its init() fetches through wasm-fetch.js, whose errors name the README's
// "Bundlers" section, and has no default URL: `import.meta.url` would tie every entry to
// the file's place, which only kiretsu.js (the browsers') relies on.
let glue = read(`${dir}/kiretsu.js`);
const glueDefault = "module_or_path = new URL('kiretsu_bg.wasm', import.meta.url);";
const glueFetch = 'module_or_path = fetch(module_or_path);';
for (const line of [glueDefault, glueFetch]) if (glue.split(line).length !== 2) fail(`the glue has no single \`${line}\``);
glue = glue.replace(glueDefault, `throw new Error('kiretsu: kiretsu-glue.js loads no .wasm of its own; import ${entry}');`)
  .replace(glueFetch, 'module_or_path = kiretsuFetchWasm(module_or_path);');
if (glue.includes('import.meta')) fail('the glue still names import.meta');
// buildPattern hands its worker the module init() compiled, which the glue keeps to itself.
if (!/^ {4}wasmModule = module;$/m.test(glue)) fail('the glue keeps no `wasmModule`');
glue += '\n// The compiled module, for buildPattern\'s worker (kiretsu-build-pattern.js).\n__wbg_init.kiretsuModule = () => wasmModule;\n';
write('kiretsu-glue.js', glue + ours('wasm-fetch.js'));

// ---- Declarations without the `dom` lib. wasm-bindgen's name DOM and WebAssembly types
// (`RequestInfo`, `Response`, `BufferSource`, `WebAssembly.Module`, ...) that a Node or
// worker project does not have, and `Symbol.dispose`, which needs esnext.disposable. The
// classes become "whatever the program's libs declare under that global name" (so with
// `dom` they are exactly the DOM's), the aliases their definition, and the disposable
// lib is referenced: unlike `/// <reference lib="dom" />`, this clashes with no lib
// (`webworker` declares the same globals differently).
const portableTypes = `/// <reference lib="esnext.disposable" />
/** The instance type of the global class \`Name\` where the program's libs declare it (\`dom\`, \`webworker\`, \`@types/node\`), else \`never\`. */
type KiretsuGlobal<Name extends string> = typeof globalThis extends { [K in Name]: abstract new (...args: never[]) => infer T } ? T : never;
/** The instance type of the class \`WebAssembly[Name]\` where the program's libs declare it, else \`never\`. */
type KiretsuWebAssembly<Name extends string> = typeof globalThis extends { WebAssembly: { [K in Name]: abstract new (...args: never[]) => infer T } } ? T : never;
export {};
`;
const domTypes = {
  RequestInfo: "(KiretsuGlobal<'Request'> | string)",
  URL: "KiretsuGlobal<'URL'>",
  Response: "KiretsuGlobal<'Response'>",
  BufferSource: '(ArrayBufferView | ArrayBuffer)',
};
function portable(dts, file) {
  let replaced = 0;
  // Code lines only: the doc comments keep the names readers know.
  const body = dts.split('\n').map((line) => (/^\s*(\/\*|\*|\/\/)/.test(line) ? line
    : line.replace(/\b(RequestInfo|URL|Response|BufferSource|WebAssembly\.(\w+))\b/g, (name, _, wasmClass) => {
      replaced += 1;
      return wasmClass ? `KiretsuWebAssembly<'${wasmClass}'>` : domTypes[name];
    }))).join('\n');
  if (replaced === 0) fail(`${file} names no DOM or WebAssembly type`);
  return portableTypes + body;
}
for (const f of ['kiretsu.d.ts', 'kiretsu_bg.wasm.d.ts']) write(f, portable(read(`${dir}/${f}`), f));

// ---- The entries whose init() and initSync() find the .wasm themselves when given
// nothing: their declarations are kiretsu.d.ts's with that argument optional.
const dts = read(`${dir}/kiretsu.d.ts`);
const initSyncDecl = /^export function initSync\((\w+): (.*)\): InitOutput;$/m.exec(dts) ?? fail('no initSync declaration');
const initDecl = /^export default function __wbg_init ?\((.*)\): Promise<InitOutput>;$/m.exec(dts) ?? fail('no init declaration');
const initSyncOptional = `export function initSync(${initSyncDecl[1]}?: ${initSyncDecl[2]}): InitOutput;`;

function selfLoadingTypes(about, from) {
  return `// ${about}
import type { InitInput, InitOutput, SyncInitInput } from './kiretsu-glue.js';
export * from './kiretsu-glue.js';

/**
 * Instantiates kiretsu's WebAssembly; later calls resolve to the same output.
 * With no argument: ${from}. Otherwise as \`init\` of kiretsu.js: a URL to fetch,
 * a response, bytes or a compiled module.
 */
export default function init(${initDecl[1]}): Promise<InitOutput>;

/**
 * Instantiates kiretsu's WebAssembly synchronously. With no argument: ${from}.
 * Otherwise from the bytes or compiled module given.
 */
${initSyncOptional}
`;
}
write('kiretsu-node.d.ts', selfLoadingTypes(`The \`node\` export condition of \`${entry}\`.`,
  'kiretsu_bg.wasm, read from next to this module'));
write('kiretsu-inline.d.ts', selfLoadingTypes(`\`${entry}/inline\`: the .wasm inlined, for bundlers that do not copy it.`, 'the bytes inlined in this module'));
// A CommonJS declaration file may not re-export an ES module's, so the whole of it.
write('kiretsu-node.d.cts', dts.replace(initSyncDecl[0], initSyncOptional));

// ---- buildPattern, the browsers' entry's alone: kiretsu.d.ts declares it, and
// kiretsu-glue.d.ts, what the other entries' declarations re-export, is the glue's.
write('kiretsu-glue.d.ts', read(`${dir}/kiretsu.d.ts`));
write('kiretsu.d.ts', `${read(`${dir}/kiretsu.d.ts`)}
/**
 * Builds the pattern \`Fracture.bakePattern(outline, options)\` would, in a Web Worker (off
 * this thread: the page keeps drawing), and resolves to its bytes for
 * \`Fracture.fromPattern(bytes, options)\`. Needs \`init()\` first: the worker is given the
 * compiled module. Rejects with the \`Error\` \`bakePattern\` would throw.
 */
export function buildPattern(outline: OutlineInput, options?: FractureOptions): Promise<Uint8Array>;
`);
write('kiretsu-build-pattern.js', ours('build-pattern.js'));
write('kiretsu-worker.js', ours('worker.js'));
write('kiretsu.js', ours('browser.js'));
write('kiretsu-load.js', ours('load.js'));
write('kiretsu-node.js', ours('node.js'));
write('kiretsu-inline.js', ours('inline.js'));
write('kiretsu-wasm-base64.js', "// kiretsu_bg.wasm as base64, for kiretsu-inline.js.\nexport default '" +
  fs.readFileSync(`${dir}/kiretsu_bg.wasm`).toString('base64') + "';\n");

// CommonJS for require('kiretsu'): the Node entry with everything it imports, bundled.
// `import.meta.url` (the module's own URL, where the .wasm is looked up) becomes the file's.
await build({
  entryPoints: [`${dir}/kiretsu-node.js`],
  outfile: `${dir}/kiretsu-node.cjs`,
  bundle: true,
  format: 'cjs',
  platform: 'node',
  target: 'node18',
  define: { 'import.meta.url': 'kiretsuModuleUrl' },
  banner: { js: "// kiretsu-node.js bundled as CommonJS by esbuild.\nconst kiretsuModuleUrl = require('node:url').pathToFileURL(__filename).href;" },
  logLevel: 'warning',
});

