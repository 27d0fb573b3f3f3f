// The playground's entry: load the wasm package and Rapier exactly as a game would, then start.
import RAPIER from '@dimforge/rapier2d-compat';
import init from 'kiretsu';
import { Playground } from './playground';
import './style.css';

async function start(): Promise<void> {
  await Promise.all([init(), RAPIER.init()]);
  new Playground(RAPIER);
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
