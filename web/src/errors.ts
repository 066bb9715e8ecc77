// Errors the page shows instead of going blank: a bad URL parameter, a scene
// the core refused, no WebGL2, a failed load. Also catches stray errors.

const box = (): HTMLElement => document.getElementById("error")!;

export function showError(title: string, detail: string): void {
  const el = box();
  el.replaceChildren();
  const h = document.createElement("h2");
  h.textContent = title;
  const pre = document.createElement("pre");
  pre.textContent = detail;
  const hint = document.createElement("p");
  hint.textContent = "Fix the scene or the URL and reload; ?scene=default always works.";
  el.append(h, pre, hint);
  el.hidden = false;
  document.body.dataset["state"] = "error";
}

/** A message on the page that goes away by itself (a rejected panel change). */
export function toast(text: string, ms = 6000): void {
  const el = document.getElementById("toast")!;
  el.textContent = text;
  el.hidden = false;
  window.clearTimeout(Number(el.dataset["timer"] ?? 0));
  el.dataset["timer"] = String(window.setTimeout(() => (el.hidden = true), ms));
}

export function catchStrayErrors(): void {
  window.addEventListener("error", (e) => showError("Something went wrong", String(e.message)));
  window.addEventListener("unhandledrejection", (e) => showError("Something went wrong", String(e.reason)));
}
