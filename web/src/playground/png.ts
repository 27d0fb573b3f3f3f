// The PNG export: the stage's pixels as they are on the canvas, downloaded.

import type { Rect } from '../view';

/** Downloads the `stage` part of `canvas` as `name`; calls `failed` if no PNG could be made. */
export function exportPng(canvas: HTMLCanvasElement, stage: Rect, name: string, failed: () => void): void {
  const out = document.createElement('canvas');
  out.width = stage.w;
  out.height = stage.h;
  const ctx = out.getContext('2d');
  if (!ctx) return;
  ctx.drawImage(canvas, stage.x, stage.y, stage.w, stage.h, 0, 0, stage.w, stage.h);
  out.toBlob((blob) => {
    if (!blob) {
      failed();
      return;
    }
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    a.click();
    window.setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
  }, 'image/png');
}
