// The page's address follows the scene (a moment after each change), so a link
// reproduces it: the settings, a sample sprite's name, the strikes and, when paused, the
// time shown. A dropped image cannot be in it: then the link holds the settings alone
// (its strikes were on the image's outline).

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
    const s = cloneSettings(scene.settings), sprite = scene.sprite, dropped = sprite !== null && sprite.sample === null;
    s.strikes = dropped ? [] : strikes.map((k) => ({ ...k }));
    s.t = dropped || this.playing() || !scene.fracture || strikes.length === 0 ? null : scene.fracture.time;
    s.autoplay = scene.settings.autoplay;
    const params = new URLSearchParams(toQuery(s));
    if (sprite?.sample) {
      params.set('sprite', sprite.sample);
      if (!scene.textured) params.set('texture', '0');
    }
    const text = params.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
    const q = text.length > 0 ? `?${text}` : '';
    if (q !== location.search) history.replaceState(null, '', `${location.pathname}${q}${location.hash}`);
  }
}
