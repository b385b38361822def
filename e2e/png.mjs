// Minimal PNG decoder (no dependencies) for checking screenshots.
// Supports 8-bit, non-interlaced greyscale (0), RGB (2), grey+alpha (4) and RGBA (6):
// everything Chromium's screenshots use. Returns { width, height, channels, data }
// with `data` as raw 8-bit samples, rows unfiltered.

import zlib from 'node:zlib';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
const CHANNELS = { 0: 1, 2: 3, 4: 2, 6: 4 };

export function decodePng(buf) {
  if (!Buffer.isBuffer(buf)) buf = Buffer.from(buf);
  if (buf.length < 8 || !buf.subarray(0, 8).equals(SIGNATURE)) throw new Error('not a PNG');
  let off = 8;
  let ihdr = null;
  const idat = [];
  while (off + 8 <= buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString('latin1', off + 4, off + 8);
    const body = buf.subarray(off + 8, off + 8 + len);
    off += 12 + len; // length + type + body + crc
    if (type === 'IHDR') {
      ihdr = {
        width: body.readUInt32BE(0),
        height: body.readUInt32BE(4),
        depth: body[8],
        colorType: body[9],
        interlace: body[12],
      };
    } else if (type === 'IDAT') idat.push(body);
    else if (type === 'IEND') break;
  }
  if (!ihdr) throw new Error('PNG without IHDR');
  const { width, height, depth, colorType, interlace } = ihdr;
  const channels = CHANNELS[colorType];
  if (depth !== 8 || !channels || interlace !== 0) {
    throw new Error(`unsupported PNG: depth ${depth}, color type ${colorType}, interlace ${interlace}`);
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const bpp = channels; // bytes per pixel at depth 8
  const stride = width * bpp;
  if (raw.length < height * (stride + 1)) throw new Error('PNG data too short');
  const out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = y * (stride + 1) + 1;
    const dst = y * stride;
    const prev = dst - stride; // previous output row (invalid when y == 0)
    for (let x = 0; x < stride; x++) {
      const a = x >= bpp ? out[dst + x - bpp] : 0;
      const b = y > 0 ? out[prev + x] : 0;
      const c = x >= bpp && y > 0 ? out[prev + x - bpp] : 0;
      let v = raw[src + x];
      switch (filter) {
        case 0: break;
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) >> 1; break;
        case 4: {
          const p = a + b - c;
          const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw new Error(`bad PNG filter ${filter} in row ${y}`);
      }
      out[dst + x] = v & 0xff;
    }
  }
  return { width, height, channels, data: out };
}

/**
 * Simple statistics to tell a rendered picture from a blank one:
 * number of distinct RGB colours, share of the most common colour,
 * and the standard deviation of luma.
 */
export function imageStats(img) {
  const { width, height, channels, data } = img;
  const n = width * height;
  const counts = new Map();
  let sum = 0, sumSq = 0;
  for (let i = 0; i < n; i++) {
    const o = i * channels;
    const r = data[o];
    const g = channels >= 3 ? data[o + 1] : r;
    const b = channels >= 3 ? data[o + 2] : r;
    const key = (r << 16) | (g << 8) | b;
    counts.set(key, (counts.get(key) || 0) + 1);
    const l = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    sum += l;
    sumSq += l * l;
  }
  let top = 0;
  for (const c of counts.values()) if (c > top) top = c;
  const mean = sum / n;
  return {
    width,
    height,
    distinctColors: counts.size,
    dominantShare: top / n,
    lumaMean: mean,
    lumaStd: Math.sqrt(Math.max(0, sumSq / n - mean * mean)),
  };
}

/**
 * Throws unless the picture looks rendered: not one flat colour (or a few), and not all but
 * a handful of pixels in the background colour. Anti-aliased text alone gives dozens of
 * colours, so a page with just a heading passes; an empty or never-painted canvas does not.
 */
export function assertNotBlank(img, label = 'screenshot') {
  const s = imageStats(img);
  const ok = s.distinctColors >= 16 && s.dominantShare < 0.999 && s.lumaStd > 0.5;
  if (!ok) {
    throw new Error(`${label} looks blank: ${JSON.stringify(s)}`);
  }
  return s;
}
