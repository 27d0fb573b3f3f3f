// The sprite controls: the picker of the samples (and of the image dropped, while it is the
// object), a PNG of one's own dropped anywhere on the page or opened from a file, and
// the texture on or off. A dropped image cannot be in a URL: the panel says so while it
// is the object.

import { byId, errorText } from './dom';
import type { Messages } from './messages';
import type { Scene } from './scene';
import { fileSprite, isSampleName, sampleSprite } from './sprite';
import type { Sprite } from './sprite';
import { SAMPLES } from './sprites';

/** The picker's value for the settings' shape (no sprite), and for a dropped image. */
const NONE = '';
const DROPPED = 'dropped';

/** What the sprite controls ask of the page. */
export interface SpriteHost {
  /** Makes the object from `sprite` (null: the settings' shape); says whether it could. */
  useSprite(sprite: Sprite | null): boolean;
  scheduleUrl(): void;
}

export class SpritePicker {
  constructor(
    private readonly scene: Scene,
    private readonly messages: Messages,
    private readonly host: SpriteHost,
  ) {}

  build(): void {
    const picker = byId('sprite', HTMLSelectElement);
    picker.add(new Option('None (the shape above)', NONE));
    for (const s of SAMPLES) picker.add(new Option(s.label, s.name));
    picker.addEventListener('change', () => {
      const name = picker.value;
      if (name === NONE) this.host.useSprite(null);
      else if (isSampleName(name)) this.use(() => sampleSprite(name));
      this.sync();
    });
    const texture = byId('texture', HTMLInputElement);
    texture.addEventListener('change', () => {
      this.scene.setTextured(texture.checked);
      this.host.scheduleUrl();
    });
    const file = byId('sprite-file', HTMLInputElement);
    byId('sprite-open', HTMLButtonElement).addEventListener('click', () => file.click());
    file.addEventListener('change', () => {
      const f = file.files?.[0];
      if (f) void this.open(f);
      file.value = '';
    });
    // A file dropped anywhere on the page.
    window.addEventListener('dragover', (e) => {
      if (e.dataTransfer?.types.includes('Files')) {
        e.preventDefault();
        e.dataTransfer.dropEffect = 'copy';
      }
    });
    window.addEventListener('drop', (e) => {
      const f = e.dataTransfer?.files[0];
      if (!f) return;
      e.preventDefault();
      void this.open(f);
    });
  }

  /** Reads `file` as the object's sprite, or says on the page why it cannot be one. */
  async open(file: File): Promise<void> {
    let sprite: Sprite;
    try {
      sprite = await fileSprite(file);
    } catch (e) {
      this.messages.show(errorText(e));
      return;
    }
    if (this.host.useSprite(sprite)) this.messages.show(`${sprite.label}: its alpha is the outline, its picture the texture.`, 'info');
    this.sync();
  }

  /** Makes the object from the sprite `make` gives, or says why not. */
  private use(make: () => Sprite): void {
    let sprite: Sprite;
    try {
      sprite = make();
    } catch (e) {
      this.messages.show(errorText(e));
      return;
    }
    this.host.useSprite(sprite);
  }

  /** Puts the scene's sprite into the controls. */
  sync(): void {
    const picker = byId('sprite', HTMLSelectElement), sprite = this.scene.sprite;
    let dropped = [...picker.options].find((o) => o.value === DROPPED);
    if (sprite && sprite.sample === null) {
      if (!dropped) picker.add((dropped = new Option('', DROPPED)));
      dropped.text = `Dropped: ${sprite.label}`;
    } else dropped?.remove();
    picker.value = sprite ? (sprite.sample ?? DROPPED) : NONE;
    const texture = byId('texture', HTMLInputElement);
    texture.checked = this.scene.textured;
    texture.disabled = sprite === null;
    byId('sprite-note', HTMLParagraphElement).hidden = !(sprite && sprite.sample === null);
  }
}
