// The player's chrome (js/chrome.js, keys.js, overlay.js, theme.js, toolbar.js): sizing to
// the container, the keyboard shortcuts and how they share the keys with Logo, names and the
// legend, the scale bar, a trail's width under zoom, and an accessible name on every control.

import { test } from "node:test";
import assert from "node:assert/strict";
import widget from "../../js/widget.js";
import { fittedSize, MIN_CANVAS_WIDTH } from "../../js/chrome.js";
import { shortcutAction } from "../../js/keys.js";
import { axisLabel, inkFor, niceDown, niceUp, scaleBar } from "../../js/overlay.js";
import { STYLE } from "../../js/theme.js";
import { FakeModel, DEFAULT_TRAITS, fakeWindow, initialSpecs, observerSpec, walkChunk } from "./helpers.mjs";

function mount(traits = {}) {
  const { window, el } = fakeWindow();
  const model = new FakeModel({ ...DEFAULT_TRAITS, snapshot: new DataView(walkChunk(10)), shown_tick: 10, tick: 10, ...traits });
  const cleanup = widget.render({ model, el });
  const view = el.children[0].__mwturtle;
  window.frame();
  return { window, el, model, cleanup, view };
}

const key = (key, extra = {}) => ({ key, code: "", ctrlKey: false, metaKey: false, altKey: false, ...extra });
const all = (node) => [node, ...node.children.flatMap(all)];

test("the canvas keeps the declared size where it fits, else the container's width and its aspect", () => {
  assert.deepEqual(fittedSize(640, 480, 1200), [640, 480]);
  assert.deepEqual(fittedSize(640, 480, 0), [640, 480], "not yet on the page");
  assert.deepEqual(fittedSize(640, 480, 560), [560, 420]);
  assert.deepEqual(fittedSize(400, 300, 20), [MIN_CANVAS_WIDTH, 120]);
});

test("the container narrows: the canvas follows, with its pixels, and a zoom shows the same part", () => {
  const { window, view } = mount({ width: 640, height: 480 });
  view.act("zoom-in");
  const zoomed = view.player.viewport().scale;
  view.root.clientWidth = 322; // what a ResizeObserver sees; then the view resizes
  view._resize();
  window.frame();
  assert.deepEqual([view.player.width, view.player.height], [320, 240]);
  assert.equal(view.canvas.width, 320, "the canvas's own pixels, not a stretched picture");
  assert.equal(view.canvas.style.width, "320px");
  assert.equal(view.player.viewport().scale, zoomed / 2);
});

test("the shortcuts: plain keys while the page does not listen, Alt with the key once it does", () => {
  assert.equal(shortcutAction(key(" "), false), "play");
  assert.equal(shortcutAction(key("ArrowLeft"), false), "step-back");
  assert.equal(shortcutAction(key("F"), false), "fit");
  assert.equal(shortcutAction(key("x"), false), null);
  assert.equal(shortcutAction(key(" ", { ctrlKey: true }), false), null, "Ctrl is the notebook's");
  assert.equal(shortcutAction(key(" "), true), null, "the page's key");
  assert.equal(shortcutAction(key(" ", { altKey: true, code: "Space" }), true), "play");
  assert.equal(shortcutAction(key("ƒ", { altKey: true, code: "KeyF" }), true), "fit", "a Mac's Alt+f");
});

test("space plays and pauses, the arrows step, Home and End jump, + zooms, n shows names", () => {
  const { window, view } = mount();
  const press = (name, extra) => view.canvas.dispatch("keydown", key(name, extra));
  assert.equal(press(" ").defaultPrevented, true, "no scrolling");
  assert.equal(view.playing, true);
  press(" ");
  assert.equal(view.playing, false);
  press("Home");
  assert.equal(view.tick, 0);
  press("ArrowRight");
  press("ArrowRight");
  press("ArrowLeft");
  assert.equal(view.tick, 1);
  press("End");
  assert.equal(view.tick, 10);
  const scale = view.player.viewport().scale;
  press("+");
  assert.equal(view.player.viewport().scale, scale * 1.25);
  press("n");
  window.frame();
  assert.equal(view.toolbarRow.querySelector("[data-action=names]").getAttribute("aria-pressed"), "true");
  assert.equal(view.chrome.legend.getAttribute("hidden"), null);
  assert.deepEqual(view.chrome.legend.children.map((item) => item.children[1].textContent), ["a", "b"]);
  assert.deepEqual(view.canvas.context.texts, ["a", "b"], "each name beside its turtle on the canvas");
  assert.equal(press("x").defaultPrevented, false, "not a shortcut: left alone");
});

test("on a live page that listens, plain keys go to Logo and Alt keys are the player's", () => {
  const { model, view } = mount({ live: true, listens: true });
  view.canvas.dispatch("keydown", key(" "));
  assert.equal(view.playing, false);
  const inputs = () => model.sent.filter((message) => message.type === "input");
  assert.deepEqual(inputs().at(-1).events, [{ kind: "key", key: " " }]);
  view.canvas.dispatch("keydown", key(" ", { altKey: true, code: "Space" }));
  assert.equal(view.playing, true);
  assert.equal(inputs().length, 1, "a shortcut never reaches Logo");
});

test("a live page that does not listen: the shortcut keys are the player's, the others Logo's", () => {
  const { model, view } = mount({ live: true, listens: false });
  view.canvas.dispatch("keydown", key(" "));
  view.canvas.dispatch("keydown", key("q"));
  assert.equal(view.playing, true);
  assert.deepEqual(model.sent.filter((message) => message.type === "input").map((message) => message.events[0].key), ["q"]);
});

test("a trail keeps its width on screen under zoom (the PNG's width when the whole page shows)", () => {
  const { window, view } = mount({ width: 640, height: 480 });
  const widths = () => view.player.layerContext.strokeWidths;
  assert.deepEqual([...new Set(widths())], [1]);
  for (let index = 0; index < 8; index += 1) view.act("zoom-in");
  window.frame();
  assert.ok(view.player.viewport().scale > 5);
  assert.deepEqual([...new Set(widths())], [1], "not 6 pixels");
  view.act("fit");
  window.frame();
  assert.deepEqual([...new Set(widths())], [1]);
});

test("the scale bar: 1, 2 or 5 times a power of ten steps, at most 100 pixels", () => {
  assert.deepEqual(scaleBar(1), { steps: 100, pixels: 100 });
  assert.deepEqual(scaleBar(0.3), { steps: 200, pixels: 60 });
  assert.equal(scaleBar(7.5).steps, 10);
  assert.equal(niceDown(99), 50);
  assert.equal(niceUp(61), 100);
  assert.equal(axisLabel(0.30000000000000004, 0.1), "0.3");
  assert.deepEqual(inkFor([255, 255, 255]), [0, 0, 0]);
  assert.deepEqual(inkFor([0, 0, 0]), [255, 255, 255]);
  const { window, view } = mount();
  assert.equal(view.chrome.overlay.scaleText.textContent, "200 steps", "a 320 px canvas shows a 640-step page at 0.5");
  assert.equal(view.chrome.overlay.scaleBar.style.width, "100px");
  for (let index = 0; index < 4; index += 1) view.act("zoom-in");
  window.frame();
  assert.equal(view.chrome.overlay.scaleText.textContent, "50 steps");
  assert.equal(view.chrome.overlay.scaleBar.style.width, `${50 * 0.5 * 1.25 ** 4}px`);
});

test("every control has an accessible name; icons are hidden from screen readers", () => {
  const { view, model } = mount({ pages: ["page1", "page2"], observer_turtles: [-1, 0, 1] });
  const slider = { kind: "slider", name: "speed_of_a", label: "speed of a", group: "interface", min: 0, max: 10, step: 1, value: 3, entry: true };
  const readout = { kind: "readout", name: "box1", label: "text1", group: "interface", box: 0 };
  model.set("controls", [observerSpec(["page", "a", "b"]), ...initialSpecs({ a: { velocity: [1, 2], mass: 1 } }), slider, readout]);
  const controls = all(view.root).filter((node) => ["BUTTON", "SELECT", "INPUT", "CANVAS", "OUTPUT"].includes(node.tagName));
  assert.ok(controls.length >= 22, `${controls.length}`);
  for (const node of controls) {
    const name = node.getAttribute("aria-label") || node.textContent;
    assert.ok(name && name.trim(), `${node.tagName} ${JSON.stringify(node.attributes)} has no name`);
  }
  const labels = controls.map((node) => node.getAttribute("aria-label"));
  assert.ok(labels.includes("restart playback (Home)"), "not 'reset': the project's reset is another thing");
  assert.ok(labels.includes("show the whole page (0)"));
  assert.ok(labels.includes("seen from"));
  for (const button of all(view.toolbarRow).filter((node) => node.tagName === "BUTTON")) assert.match(button.innerHTML ?? "", /aria-hidden="true"/, JSON.stringify(button.attributes));
  // Each button's tooltip says what it does, and its key where it has one.
  const titles = Object.fromEntries(all(view.toolbarRow).filter((node) => node.tagName === "BUTTON").map((button) => [button.getAttribute("data-action") ?? button.getAttribute("data-export"), button.getAttribute("title")]));
  assert.equal(titles.play, "play (space)");
  assert.equal(titles.reset, "restart playback (Home)");
  assert.equal(titles.fit, "fit what is drawn (f)");
  assert.equal(titles.png, "download a PNG picture of what is on screen");
  for (const [action, title] of Object.entries(titles)) assert.ok(title && title.length > 3, `${action} has no tooltip`);
});

test("the theme: JupyterLab's variables first, then VS Code's, then light or dark fallbacks", () => {
  assert.match(STYLE, /--mwt-fg: var\(--jp-ui-font-color1, var\(--vscode-editor-foreground, var\(--mwt-own-fg\)\)\)/);
  assert.match(STYLE, /prefers-color-scheme: dark/);
  assert.match(STYLE, /forced-colors: active/);
  assert.doesNotMatch(STYLE, /#333\b/);
  const { view } = mount();
  assert.equal(view.root.children[0].tagName, "STYLE");
  assert.equal(view.status.style.cssText, undefined, "no inline colour: the theme's");
});

test("the axes: ticks 1, 2 or 5 times a power of ten steps, at least 60 pixels apart, numbered", () => {
  const { window, view } = mount(); // a 640-step page on 320 pixels: 0.5 pixel a step
  view.canvas.dispatch("keydown", key("a"));
  window.frame();
  assert.equal(view.chrome.overlay.axisStep, 200);
  assert.deepEqual(view.canvas.context.texts, ["-200", "200", "-200", "200"], "x then y");
  assert.equal(view.toolbarRow.querySelector("[data-action=axes]").getAttribute("aria-pressed"), "true");
  view.act("axes");
  window.frame();
  assert.equal(view.toolbarRow.querySelector("[data-action=axes]").getAttribute("aria-pressed"), "false");
});
