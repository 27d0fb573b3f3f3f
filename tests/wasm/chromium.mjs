// The Chromium half of a wasm test file: one blank page of the repository, served, for
// all of the file's tests.
import { after, before } from 'node:test';
import { openPage, root, serve } from './harness.mjs';

/**
 * Registers the file's `before` (serve the repository, open tests/wasm/blank.html in
 * headless Chromium) and `after` (close both) hooks; hooks the file registered earlier
 * run first. The handle's `page` and `errors` are the open page's and `url` the server's,
 * read inside tests.
 */
export function blankPage() {
  let server, browser;
  before(async () => {
    server = await serve(root);
    browser = await openPage(`${server.url}/tests/wasm/blank.html`);
  });
  after(async () => {
    await browser?.close();
    await server?.close();
  });
  return {
    get page() {
      return browser.page;
    },
    get errors() {
      return browser.errors;
    },
    get url() {
      return server.url;
    },
  };
}
