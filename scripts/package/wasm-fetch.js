
// ---- Appended to wasm-bindgen's glue (kiretsu-glue.js) by scripts/package/entries.mjs, which
// makes its init() fetch through this instead of `fetch`. A bundler that does not copy
// kiretsu_bg.wasm next to its bundle (esbuild, Rollup) leaves init() fetching a file that
// is not there; the glue's own error ("failed to fetch Wasm: 404 ...") says what but not
// why, so this one names the README's section on bundlers. The response is otherwise the
// glue's to read.
async function kiretsuFetchWasm(source) {
  const where = typeof Request === 'function' && source instanceof Request ? source.url : String(source);
  const missing = (why, cause) => new Error(
    `kiretsu: could not load its WebAssembly from ${where} (${why}). A bundler that does not ` +
    "copy kiretsu_bg.wasm next to the bundle (esbuild, Rollup) needs `import init from 'kiretsu/inline'` " +
    'or one line of configuration: see "Bundlers" in the kiretsu README.', cause === undefined ? undefined : { cause });
  let response;
  try {
    response = await fetch(source);
  } catch (e) {
    throw missing(e instanceof Error ? e.message : String(e), e);
  }
  if (!response.ok) throw missing(`${response.status} ${response.statusText}`.trim());
  return response;
}
