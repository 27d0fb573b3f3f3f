// The message line over the canvas: errors and hints, hidden after a while.

import { byId } from './dom';

export class Messages {
  /** The text shown now, or null. */
  text: string | null = null;
  private timer = 0;

  /** `pinned`: whether the message shown must stay (drawing mode's instructions). */
  constructor(private readonly pinned: () => boolean) {}

  show(text: string, kind: 'error' | 'info' = 'error', ms = 7000): void {
    const el = byId('message', HTMLDivElement);
    el.textContent = text;
    el.dataset['kind'] = kind;
    el.hidden = false;
    this.text = text;
    window.clearTimeout(this.timer);
    if (ms > 0) this.timer = window.setTimeout(() => this.hide(), ms);
  }

  hide(): void {
    if (this.pinned()) return;
    const el = byId('message', HTMLDivElement);
    el.hidden = true;
    this.text = null;
  }
}
