// Colours measured from screenshots: WCAG 2 contrast ratios of what was drawn, found by hue.
//
// A drawn element is found by its hue (text and lines are antialiased, so most of their
// pixels are blends with the background; the fully covered ones carry the element's own
// colour). For each pixel of the hue class the background is the most common colour
// around it; the element's contrast is the high end of its pixels' contrasts (the 98th
// percentile, so a handful of stray pixels cannot decide it).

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
  // At most 4000 pixels get their surround looked at (evenly spread over those found).
  const step = Math.max(1, Math.floor(found.length / 4000));
  const measured = [];
  for (let k = 0; k < found.length; k += step) {
    const [x, y, c] = found[k];
    const counts = new Map();
    for (let dy = -6; dy <= 6; dy++) {
      for (let dx = -6; dx <= 6; dx++) {
        const xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
        const n = px(xx, yy);
        if (inClass(n)) continue;
        const key = (n[0] << 16) | (n[1] << 8) | n[2];
        counts.set(key, (counts.get(key) || 0) + 1);
      }
    }
    let best = -1, bg = null;
    for (const [key, n] of counts) if (n > best) [best, bg] = [n, [key >> 16, (key >> 8) & 255, key & 255]];
    if (bg) measured.push({ ratio: contrastRatio(c, bg), ink: c, background: bg });
  }
  measured.sort((a, b) => b.ratio - a.ratio);
  const at = measured[Math.min(measured.length - 1, Math.floor(measured.length * 0.02))];
  return { count: found.length, ...at };
}
