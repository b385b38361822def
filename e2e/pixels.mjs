// Colours measured from screenshots: WCAG 2 contrast ratios of what was drawn, found by hue.
//
// An element is found by its hue: text and lines are antialiased, so most of their pixels
// are blends with whatever lies around them, but the fully covered ones all carry the one
// colour the element was drawn in, which is then the most frequent exact colour of that hue.
// Its background is the most frequent other colour around those pixels.

/** WCAG 2 relative luminance of an sRGB colour [r, g, b] (0–255). */
export function luminance([r, g, b]) {
  const ch = (v) => {
    v /= 255;
    return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * ch(r) + 0.7152 * ch(g) + 0.0722 * ch(b);
}

/** WCAG 2 contrast ratio of two colours, 1 to 21. */
export function contrastRatio(a, b) {
  const [x, y] = [luminance(a), luminance(b)];
  return (Math.max(x, y) + 0.05) / (Math.min(x, y) + 0.05);
}

/** Hue (degrees), saturation and value (0–1) of [r, g, b]. */
export function hsv([r, g, b]) {
  const max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
  let h = 0;
  if (d > 0) {
    if (max === r) h = ((g - b) / d) % 6;
    else if (max === g) h = (b - r) / d + 2;
    else h = (r - g) / d + 4;
    h = (h * 60 + 360) % 360;
  }
  return { h, s: max ? d / max : 0, v: max / 255 };
}

/**
 * The contrast of the element(s) of one hue in a decoded PNG ({width, height, channels, data}).
 * `hue`: [from, to] degrees; `region`: {x, y, w, h} in pixels (default: all); `minSat`.
 * Returns {count, ratio, ink, background} (ratio 0 and count 0 when nothing of that hue is drawn).
 */
export function hueContrast(png, { hue: [h0, h1], region, minSat = 0.45, minValue = 0.15 }) {
  const { width, height, channels, data } = png;
  const R = region || { x: 0, y: 0, w: width, h: height };
  const px = (x, y) => {
    const i = (y * width + x) * channels;
    return [data[i], data[i + 1], data[i + 2]];
  };
  const inClass = (c) => {
    const { h, s, v } = hsv(c);
    return s >= minSat && v >= minValue && (h0 <= h1 ? h >= h0 && h <= h1 : h >= h0 || h <= h1);
  };
  const found = [];
  for (let y = R.y; y < Math.min(R.y + R.h, height); y++) {
    for (let x = R.x; x < Math.min(R.x + R.w, width); x++) {
      const c = px(x, y);
      if (inClass(c)) found.push([x, y, c]);
    }
  }
  if (!found.length) return { count: 0, ratio: 0, ink: null, background: null };
  const key = (c) => (c[0] << 16) | (c[1] << 8) | c[2];
  const unkey = (k) => [k >> 16, (k >> 8) & 255, k & 255];
  const tally = new Map();
  for (const [, , c] of found) tally.set(key(c), (tally.get(key(c)) || 0) + 1);
  const [inkKey, inkCount] = [...tally].sort((a, b) => b[1] - a[1])[0];
  const ink = unkey(inkKey);
  const around = new Map();
  const at = found.filter(([, , c]) => key(c) === inkKey);
  const step = Math.max(1, Math.floor(at.length / 500));
  for (let k = 0; k < at.length; k += step) {
    const [x, y] = at[k];
    for (let dy = -6; dy <= 6; dy++) {
      for (let dx = -6; dx <= 6; dx++) {
        const xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
        const n = px(xx, yy);
        if (inClass(n)) continue;
        around.set(key(n), (around.get(key(n)) || 0) + 1);
      }
    }
  }
  const bgEntry = [...around].sort((a, b) => b[1] - a[1])[0];
  if (!bgEntry) return { count: found.length, ratio: 0, ink, background: null };
  const background = unkey(bgEntry[0]);
  return { count: found.length, inkCount, ratio: contrastRatio(ink, background), ink, background };
}
