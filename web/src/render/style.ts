// The look both renderers share: the paper's colours and the width of the crack lines.

/** The paper's colours, as the engine's tiny-skia style has them. */
export const COLORS = {
  background: 'rgb(246,244,238)',
  main: 'rgb(92,178,84)',
  fragment: 'rgb(244,204,52)',
  border: 'rgba(20,40,20,0.275)',
  outline: 'rgb(34,52,34)',
  crack: 'rgb(24,20,18)',
  tip: 'rgb(214,38,38)',
  arrow: 'rgb(225,90,20)',
  /** A textured piece's rim along its broken edges: its cross-section, shading the image (the engine's `Style::textured()`). */
  rim: 'rgba(16,10,6,0.47)',
} as const;

/** Width of a textured piece's rim, inward from the broken edge, in CSS px (the engine's 3 px). */
export const RIM_WIDTH = 3;

/** Line widths in canvas pixels. */
export interface Widths {
  crack: number;
  tip: number;
}

/**
 * Crack lines as the paper draws them, 1.8 px, but no wider than a fifth of a cell on
 * screen (at least 1 px): small cells stay readable, and thin lines are the cheap ones
 * for a software rasteriser.
 */
export function widthsFor(cellPx: number, dpr: number): Widths {
  const crack = Math.min(1.8, Math.max(1, 0.18 * cellPx)) * dpr;
  return { crack, tip: Math.min(2.4, Math.max(1.4, 0.3 * cellPx)) * dpr };
}

