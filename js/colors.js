// The MicroWorlds-style colour table, mirroring mwturtle/world/colors.py: numbers 0-139 in
// hue families of ten; 10k+5 is the pure colour, lower numbers darken it to black, higher
// ones lighten it toward white (the gray family reaches white at 9).

export const FAMILY_COUNT = 14;
export const COLOR_COUNT = 10 * FAMILY_COUNT;
const PURE_SHADE = 5;

// The pure colour (shade 5) of each family, by family number (same values as colors.py).
export const FAMILIES = [
  [128, 128, 128], // gray
  [220, 40, 35], // red
  [245, 130, 30], // orange
  [150, 95, 50], // brown
  [240, 215, 30], // yellow
  [40, 160, 60], // green
  [120, 210, 40], // lime
  [40, 190, 160], // turquoise
  [40, 200, 220], // cyan
  [60, 150, 230], // sky
  [40, 70, 200], // blue
  [130, 70, 190], // violet
  [200, 50, 170], // magenta
  [240, 130, 160], // pink
];

// Python's round(): halves go to the even neighbour, so both sides agree on every channel.
export function roundHalfEven(value) {
  const floor = Math.floor(value);
  const rest = value - floor;
  if (rest > 0.5) return floor + 1;
  if (rest < 0.5) return floor;
  return floor % 2 === 0 ? floor : floor + 1;
}

/** Give the colour number in [0, 140) of any finite number (taken modulo 140). */
export function colorNumber(value) {
  let number = value % COLOR_COUNT;
  if (number < 0) number += COLOR_COUNT;
  return number >= COLOR_COUNT ? 0 : number + 0;
}

/** Give [red, green, blue] bytes of a colour number. */
export function rgb(value) {
  const number = colorNumber(value);
  const family = Math.min(Math.floor(number / 10), FAMILY_COUNT - 1);
  const shade = number - 10 * family;
  const base = FAMILIES[family];
  let mixed;
  if (shade <= PURE_SHADE) {
    mixed = base.map((channel) => (channel * shade) / PURE_SHADE);
  } else {
    const steps = family === 0 ? 4 : 5;
    const lift = Math.min((shade - PURE_SHADE) / steps, 1);
    mixed = base.map((channel) => channel + (255 - channel) * lift);
  }
  return mixed.map((channel) => Math.min(255, Math.max(0, roundHalfEven(channel))));
}

/** Give a CSS colour string for RGB bytes, darkened by `shade` (1 = as is). */
export function cssColor([red, green, blue], shade = 1) {
  if (shade === 1) return `rgb(${red},${green},${blue})`;
  return `rgb(${roundHalfEven(red * shade)},${roundHalfEven(green * shade)},${roundHalfEven(blue * shade)})`;
}
