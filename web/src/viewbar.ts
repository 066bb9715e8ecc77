// The view bar: named camera views, a reset, glass walls, and what is drawn
// in the air (spray, steam), outside the parameter panel (the pot's shape is the scene's: round or box as it runs). Buttons show which view and
// which looks are on; redraw is called after each click (the test page has no
// animation loop).
import type { App } from "./app";
import type { ViewName } from "./render/views";

const VIEW_BUTTONS: readonly [ViewName, string, string][] = [
  ["three-quarter", "¾ view", "Three-quarter view from above: the default"],
  ["top", "top", "Straight down onto the water"],
  ["side", "side · glass", "From the side through glass walls: the bubbles rising"],
];

export class ViewBar {
  private readonly buttons = new Map<string, HTMLButtonElement>();

  constructor(private readonly app: App, private readonly root: HTMLElement, private readonly redraw: () => void) {
    this.add("reset", "reset view", "Back to the default view (three-quarter, steel walls)", () => {
      app.setView({ glass: false });
      app.goTo("three-quarter");
    });
    for (const [name, label, title] of VIEW_BUTTONS) this.add(`view-${name}`, label, title, () => app.goTo(name));
    this.add("glass", "glass walls", "Glass walls instead of steel: see into the water from the side", () => app.setView({ glass: !app.view.glass }));
    this.add("spray", "spray", "The droplets bursting bubbles throw into the air (calibrated model)", () => app.setView({ spray: !app.view.spray }));
    this.add("steam", "steam", "The mist of the vapour rising from the water (calibrated model)", () => app.setView({ steam: !app.view.steam }));
    app.onChange(() => this.refresh());
    this.refresh();
  }

  private add(id: string, label: string, title: string, action: () => void): void {
    const b = document.createElement("button");
    b.type = "button";
    b.id = `viewbar-${id}`;
    b.textContent = label;
    b.title = title;
    b.addEventListener("click", () => {
      action();
      this.redraw();
    });
    this.root.appendChild(b);
    this.buttons.set(id, b);
  }

  refresh(): void {
    const v = this.app.view;
    const current = this.app.renderer.viewName;
    for (const [name] of VIEW_BUTTONS) this.buttons.get(`view-${name}`)?.setAttribute("aria-pressed", String(current === name));
    this.buttons.get("glass")?.setAttribute("aria-pressed", String(v.glass));
    this.buttons.get("spray")?.setAttribute("aria-pressed", String(v.spray));
    this.buttons.get("steam")?.setAttribute("aria-pressed", String(v.steam));
  }
}
