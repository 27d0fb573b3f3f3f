// The page's address follows the scene (a moment after each change), so a link
// reproduces it: the settings, the strikes and, when paused, the time shown.

import { cloneSettings, toQuery } from '../settings';
import type { Scene } from './scene';

export class UrlSync {
  private timer = 0;

  constructor(private readonly scene: Scene, private readonly playing: () => boolean) {}

  /** Writes the address a moment from now (changes in a row write it once). */
  schedule(): void {
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => this.write(), 250);
  }

  write(): void {
    const scene = this.scene, strikes = scene.history.strikes;
    const s = cloneSettings(scene.settings);
    s.strikes = strikes.map((k) => ({ ...k }));
    s.t = this.playing() || !scene.fracture || strikes.length === 0 ? null : scene.fracture.time;
    s.autoplay = scene.settings.autoplay;
    const q = toQuery(s);
    if (q !== location.search) history.replaceState(null, '', `${location.pathname}${q}${location.hash}`);
  }
}
