// The playground's entry: load the wasm package exactly as a game would, then start.
import init from 'kiretsu';
import { Playground } from './playground';
import './style.css';

async function start(): Promise<void> {
  await init();
  new Playground();
}

start().catch((e: unknown) => {
  const el = document.getElementById('message');
  const text = e instanceof Error ? e.message : String(e);
  if (el) {
    el.textContent = `The playground could not start: ${text}`;
    el.hidden = false;
  }
  console.error(e);
});
