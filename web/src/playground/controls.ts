// The panel's controls: built from the settings' lists, bound to the page, and filled
// from the settings again after any change. A control given a bad value is marked and
// says why; the object keeps its old settings.

import { COLORS } from '../render';
import { PRESETS, SLOW_FACTORS, cloneSettings } from '../settings';
import type { Settings } from '../settings';
import { SHAPES } from '../shapes';
import type { ShapeName } from '../shapes';
import { byId, errorText } from './dom';
import type { DrawingMode } from './drawing';
import type { Messages } from './messages';
import type { Scene } from './scene';
import type { Sprite } from './sprite';

/** What the controls ask of the page. */
export interface ControlsHost {
  /**
   * Makes a new object for `s` (from `sprite` if given, null: the shape; the sprite shown
   * now when left out); on failure reports it (into `problems` if given) and keeps the old one.
   */
  rebuild(s: Settings, problems?: string[], sprite?: Sprite | null): boolean;
  isPlaying(): boolean;
  setPlaying(on: boolean): void;
  stepForward(): void;
  stepBack(): void;
  reset(): void;
  seek(time: number): void;
  redraw(): void;
  scheduleUrl(): void;
  exportPng(): void;
  copyLink(): void;
  /** The panel was shown or hidden (the stage changed). */
  panelToggled(): void;
}

function input(id: string): HTMLInputElement {
  return byId(id, HTMLInputElement);
}

function select(id: string): HTMLSelectElement {
  return byId(id, HTMLSelectElement);
}

function button(id: string): HTMLButtonElement {
  return byId(id, HTMLButtonElement);
}

/** The world direction of a plain click, `dir` degrees counter-clockwise from +x. */
export function directionOf(dir: number): [number, number] {
  const a = (dir * Math.PI) / 180;
  return [Math.cos(a), Math.sin(a)];
}

export class Controls {
  constructor(
    private readonly scene: Scene,
    private readonly messages: Messages,
    private readonly drawing: DrawingMode,
    private readonly host: ControlsHost,
  ) {}

  private get settings(): Settings {
    return this.scene.settings;
  }

  build(): void {
    this.bindObject();
    this.bindMaterial();
    this.bindSpeed();
    this.bindStrike();
    this.bindLook();
    this.bindTime();
    this.bindExport();
  }

  /** Puts the settings into the controls (all but `except`, which keeps what the user typed). */
  sync(except?: HTMLElement): void {
    const s = this.settings;
    const set = (id: string, v: string): void => {
      const el = document.getElementById(id);
      if (el === except) return;
      if (el instanceof HTMLInputElement || el instanceof HTMLSelectElement) el.value = v;
    };
    set('shape', s.shape);
    set('model', s.model);
    set('alpha', String(s.alpha));
    set('beta', String(s.beta));
    set('gamma', String(s.gamma));
    set('dd', String(s.dd));
    set('slow', String(s.slow));
    set('reach', s.reach === null ? '' : String(s.reach));
    set('cell', String(s.cell));
    set('seed', String(s.seed));
    set('dir', String(s.dir));
    set('renderer', s.renderer);
    input('anchor').checked = s.anchor;
    input('gravity').checked = s.gravity;
    set('budget', String(s.budget));
    button('draw').textContent = this.drawing.active ? 'Finish outline' : 'Draw outline';
    this.syncPlayButton();
    this.drawDial();
    this.host.redraw();
  }

  syncPlayButton(): void {
    const b = button('play'), playing = this.host.isPlaying();
    b.textContent = playing ? 'Pause' : 'Play';
    b.setAttribute('aria-pressed', playing ? 'true' : 'false');
  }

  /** Marks a control bad (or good) and says why. */
  private verdict(el: HTMLElement, problem: string | null): void {
    if (problem === null) {
      el.removeAttribute('aria-invalid');
      el.title = '';
    } else {
      el.setAttribute('aria-invalid', 'true');
      el.title = problem;
      this.messages.show(problem);
    }
  }

  private readNumber(el: HTMLInputElement, what: string): number | null {
    const raw = el.value.trim();
    const v = Number(raw);
    if (raw === '' || !Number.isFinite(v)) {
      this.verdict(el, `${what}: "${el.value}" is not a number`);
      return null;
    }
    return v;
  }

  /** Rebuilds with one setting changed (and the sprite, if given); the control shows the outcome. */
  private rebuildWith(el: HTMLElement, change: (s: Settings) => void, sprite?: Sprite | null): void {
    const s = cloneSettings(this.settings);
    change(s);
    const problems: string[] = [];
    if (this.host.rebuild(s, problems, sprite)) {
      this.verdict(el, null);
      this.messages.hide();
    } else {
      this.verdict(el, problems.join(' · ') || 'cannot build that object');
    }
    this.sync(el);
  }

  /** The object: shape (or drawing one), cell size, seed, anchoring. */
  private bindObject(): void {
    const shape = select('shape');
    for (const s of SHAPES) shape.add(new Option(s.label, s.name));
    shape.addEventListener('change', () => {
      const name = shape.value as ShapeName;
      if (name === 'custom' && this.settings.custom.length < 3) {
        this.sync();
        this.drawing.start();
        return;
      }
      // (A shape replaces the sprite.)
      this.rebuildWith(shape, (s) => (s.shape = name), null);
    });
    button('draw').addEventListener('click', () => (this.drawing.active ? this.drawing.finish() : this.drawing.start()));
    const cell = input('cell');
    cell.addEventListener('change', () => {
      const v = this.readNumber(cell, 'cell size');
      if (v !== null) this.rebuildWith(cell, (s) => (s.cell = v));
    });
    const seed = input('seed');
    seed.addEventListener('change', () => {
      const v = this.readNumber(seed, 'seed');
      if (v !== null) this.rebuildWith(seed, (s) => (s.seed = v));
    });
    button('reseed').addEventListener('click', () => {
      const v = Math.floor(Math.random() * 100000);
      this.rebuildWith(seed, (s) => (s.seed = v));
    });
    const anchor = input('anchor');
    anchor.addEventListener('change', () => this.rebuildWith(anchor, (s) => (s.anchor = anchor.checked)));
  }

  /** The material: the paper's presets, the model, α, β, γ. */
  private bindMaterial(): void {
    const presets = byId('presets', HTMLDivElement);
    for (const p of PRESETS) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `preset-${p.id}`;
      b.textContent = p.label;
      b.title = p.title;
      b.addEventListener('click', () => {
        const s = cloneSettings(this.settings);
        s.model = p.model;
        s.alpha = p.alpha;
        s.beta = p.beta;
        s.gamma = p.gamma;
        s.reach = p.reach;
        if (p.cell !== undefined) s.cell = p.cell;
        s.refineDebris = p.refineDebris;
        s.dir = -90;
        if (this.host.rebuild(s)) {
          this.messages.hide();
          for (const id of ['alpha', 'beta', 'gamma', 'reach']) this.verdict(input(id), null);
        }
        this.sync();
      });
      presets.append(b);
    }
    select('model').addEventListener('change', (e) => {
      const el = e.currentTarget as HTMLSelectElement;
      this.rebuildWith(el, (s) => (s.model = el.value === 'nodes' ? 'nodes' : 'breakpoints'));
    });
    for (const [id, key, label] of [
      ['alpha', 'alpha', 'α'],
      ['beta', 'beta', 'β'],
      ['gamma', 'gamma', 'γ'],
    ] as const) {
      const el = input(id);
      el.addEventListener('change', () => {
        const f = this.scene.fracture;
        const v = this.readNumber(el, label);
        if (v === null || !f) return;
        const m = { alpha: this.settings.alpha, beta: this.settings.beta, gamma: this.settings.gamma };
        m[key] = v;
        try {
          f.setMaterial(m.alpha, m.beta, m.gamma);
        } catch (e) {
          this.verdict(el, errorText(e));
          return;
        }
        this.settings[key] = v;
        this.verdict(el, null);
        this.messages.hide();
        this.host.scheduleUrl();
      });
    }
  }

  /** Δd per step and the slow-motion factor. */
  private bindSpeed(): void {
    const slow = select('slow');
    for (const k of SLOW_FACTORS) slow.add(new Option(k === 1 ? 'off (1×)' : `${k}×`, String(k)));
    const dd = input('dd');
    dd.addEventListener('change', () => {
      const v = this.readNumber(dd, 'Δd');
      if (v === null) return;
      if (this.applyStep(v, this.settings.slow, dd)) this.settings.dd = v;
    });
    slow.addEventListener('change', () => {
      const v = Number(slow.value);
      if (this.applyStep(this.settings.dd, v, slow)) this.settings.slow = v;
    });
  }

  private applyStep(dd: number, slow: number, el: HTMLElement): boolean {
    const f = this.scene.fracture;
    if (!f) return false;
    try {
      f.stepSize = dd * slow;
    } catch (e) {
      this.verdict(el, errorText(e));
      return false;
    }
    this.verdict(el, null);
    this.messages.hide();
    this.host.scheduleUrl();
    return true;
  }

  /** A strike's reach and the direction of a plain click (typed, or turned on the dial). */
  private bindStrike(): void {
    const reach = input('reach');
    reach.addEventListener('change', () => {
      const raw = reach.value.trim();
      if (raw === '' || raw === '∞' || raw.toLowerCase() === 'inf') {
        this.settings.reach = null;
        this.verdict(reach, null);
        this.messages.hide();
      } else {
        const v = this.readNumber(reach, 'reach');
        if (v === null) return;
        if (!(v > 0)) {
          this.verdict(reach, `reach must be positive (or empty for unlimited), got ${v}`);
          return;
        }
        this.settings.reach = v;
        this.verdict(reach, null);
        this.messages.hide();
      }
      this.host.scheduleUrl();
    });
    const dir = input('dir');
    dir.addEventListener('change', () => {
      const v = this.readNumber(dir, 'direction');
      if (v === null) return;
      this.settings.dir = v;
      this.verdict(dir, null);
      this.drawDial();
      this.host.scheduleUrl();
    });
    const dial = byId('dial', HTMLCanvasElement);
    const aim = (e: PointerEvent): void => {
      const r = dial.getBoundingClientRect();
      const x = e.clientX - r.left - r.width / 2, y = -(e.clientY - r.top - r.height / 2);
      if (Math.hypot(x, y) < 3) return;
      this.settings.dir = Math.round((Math.atan2(y, x) * 180) / Math.PI / 5) * 5;
      dir.value = String(this.settings.dir);
      this.verdict(dir, null);
      this.drawDial();
      this.host.scheduleUrl();
    };
    dial.addEventListener('pointerdown', (e) => {
      dial.setPointerCapture(e.pointerId);
      aim(e);
    });
    dial.addEventListener('pointermove', (e) => {
      if (dial.hasPointerCapture(e.pointerId)) aim(e);
    });
  }

  /** The renderer, gravity and the debris budget. */
  private bindLook(): void {
    const renderer = select('renderer');
    renderer.addEventListener('change', () => {
      this.settings.renderer = renderer.value === 'skia' ? 'skia' : '2d';
      this.host.redraw();
      this.host.scheduleUrl();
    });
    const gravity = input('gravity');
    gravity.addEventListener('change', () => {
      this.scene.setGravity(gravity.checked);
      this.host.scheduleUrl();
    });
    const budget = input('budget');
    budget.addEventListener('change', () => {
      const v = this.readNumber(budget, 'debris budget');
      if (v === null) return;
      if (!(Number.isInteger(v) && v >= 0)) {
        this.verdict(budget, `debris budget must be a whole number of pieces, got ${v}`);
        return;
      }
      this.scene.setBudget(v);
      this.verdict(budget, null);
      this.messages.hide();
      this.host.scheduleUrl();
    });
  }

  /** Play, step, step back, reset and the timeline. */
  private bindTime(): void {
    button('play').addEventListener('click', () => this.host.setPlaying(!this.host.isPlaying()));
    button('step').addEventListener('click', () => this.host.stepForward());
    button('back').addEventListener('click', () => this.host.stepBack());
    button('reset').addEventListener('click', () => this.host.reset());
    const timeline = input('timeline');
    timeline.addEventListener('input', () => {
      if (this.host.isPlaying()) this.host.setPlaying(false);
      this.host.seek(Number(timeline.value));
    });
  }

  /** The PNG, the link and the panel's toggle. */
  private bindExport(): void {
    button('png').addEventListener('click', () => this.host.exportPng());
    button('link').addEventListener('click', () => this.host.copyLink());
    button('panel-toggle').addEventListener('click', () => {
      document.body.classList.toggle('panel-closed');
      this.host.panelToggled();
    });
  }

  private drawDial(): void {
    const dial = byId('dial', HTMLCanvasElement);
    const d = window.devicePixelRatio || 1;
    const size = 56;
    if (dial.width !== size * d) {
      dial.width = size * d;
      dial.height = size * d;
    }
    const ctx = dial.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(d, 0, 0, d, 0, 0);
    ctx.clearRect(0, 0, size, size);
    const c = size / 2, r = size / 2 - 4;
    ctx.strokeStyle = 'rgba(0,0,0,0.25)';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(c, c, r, 0, 2 * Math.PI);
    ctx.stroke();
    const [dx, dy] = directionOf(this.settings.dir);
    const ex = c + dx * (r - 2), ey = c - dy * (r - 2);
    ctx.strokeStyle = COLORS.arrow;
    ctx.fillStyle = COLORS.arrow;
    ctx.lineWidth = 2.5;
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(c - dx * (r - 8), c + dy * (r - 8));
    ctx.lineTo(ex - dx * 6, ey + dy * 6);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(ex, ey);
    ctx.lineTo(ex - dx * 9 - dy * 5, ey + dy * 9 - dx * 5);
    ctx.lineTo(ex - dx * 9 + dy * 5, ey + dy * 9 + dx * 5);
    ctx.closePath();
    ctx.fill();
  }
}
