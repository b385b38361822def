#!/usr/bin/env python3
"""Writes fonts/*.ttf: the only fonts the web app ships (src/main.rs installs them).

egui's own `default_fonts` (Ubuntu-Light 362 KB + Hack 309 KB, whole) were a third of the
page's wasm. This keeps, of the same fonts, the Unicode blocks the app's text uses (Latin,
Greek, punctuation, super/subscripts, maths, arrows, shapes) plus, from emoji-icon-font, the
media/dingbat symbols egui and the app may draw (⏵ ⏷ ⏸ ✔ ⚠ …), all without TrueType hinting
instructions (egui auto-hints). Committed output; rerun only to change the ranges:

    pip install fonttools==4.68.0 && python3 scripts/subset-fonts.py

Sources: the epaint_default_fonts 0.37 crate in ~/.cargo/registry (run `cargo fetch` first).
Licences: fonts/UFL.txt (Ubuntu), fonts/Hack-Regular.txt, fonts/emoji-icon-font-mit-license.txt.
"""
import glob
import os
import shutil
import sys

from fontTools import subset

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "fonts")

TEXT = [
    (0x0020, 0x007E),  # ASCII
    (0x00A0, 0x017F),  # Latin-1 supplement, Latin extended-A
    (0x0300, 0x036F),  # combining marks (where the font has them)
    (0x0370, 0x03FF),  # Greek
    (0x2000, 0x206F),  # general punctuation (– — • … ′)
    (0x2070, 0x209F),  # super- and subscripts
    (0x20AC, 0x20AC),  # €
    (0x2100, 0x214F),  # letterlike symbols
    (0x2190, 0x21FF),  # arrows
    (0x2200, 0x22FF),  # mathematical operators
    (0x2300, 0x23FF),  # miscellaneous technical
    (0x2500, 0x25FF),  # box drawing, blocks, geometric shapes (▲ ▶ ● □)
    (0x27C0, 0x27FF),  # maths symbols, supplemental arrows (⟂ ⟳)
    (0x2B00, 0x2BFF),  # miscellaneous symbols and arrows (⬆ ⬇)
    (0xFFFD, 0xFFFD),  # replacement character
]
SYMBOLS = [
    (0x2190, 0x21FF),
    (0x2300, 0x23FF),  # ⏴ ⏵ ⏶ ⏷ ⏸ ⏹ ⏺ ⏮ ⏭
    (0x25A0, 0x25FF),
    (0x2600, 0x27BF),  # miscellaneous symbols, dingbats (⚠ ✔ ✖ ☑)
    (0x27F0, 0x27FF),
    (0x2B00, 0x2BFF),
    (0x1F4BE, 0x1F4BE), (0x1F4CB, 0x1F4CB), (0x1F4F7, 0x1F4F7),  # 💾 📋 📷
    (0x1F50D, 0x1F50D), (0x1F517, 0x1F517),  # 🔍 🔗
]
# The monospace font (dotted keys, the JSON editor): text only; its box drawing and shapes
# (a third of Hack) are left to the fallbacks.
MONO = [r for r in TEXT if r[0] < 0x2300 or r[0] == 0x27C0 or r[0] == 0xFFFD]
FONTS = [
    # (source, output, ranges)
    ("Ubuntu-Light.ttf", "Ubuntu-Light-subset.ttf", TEXT),
    ("Hack-Regular.ttf", "Hack-Regular-subset.ttf", MONO),
    ("emoji-icon-font.ttf", "emoji-icon-font-subset.ttf", SYMBOLS),
]
LICENCES = ["UFL.txt", "Hack-Regular.txt", "emoji-icon-font-mit-license.txt"]


def unicodes(ranges):
    return [c for lo, hi in ranges for c in range(lo, hi + 1)]


def main():
    home = os.path.expanduser("~/.cargo/registry/src")
    found = sorted(glob.glob(os.path.join(home, "*", "epaint_default_fonts-0.37.*", "fonts")))
    if not found:
        sys.exit("subset-fonts: epaint_default_fonts 0.37 not in ~/.cargo/registry/src (run `cargo fetch`)")
    src = found[-1]
    os.makedirs(OUT, exist_ok=True)
    for name, out, ranges in FONTS:
        opts = subset.Options()
        opts.layout_features = ["*"]  # keep kerning and the rest of the shaping tables
        opts.name_IDs = ["*"]  # keep copyright/licence names
        opts.notdef_outline = True
        # No TrueType hinting instructions (half of Ubuntu-Light's bytes): egui's rasterizer
        # (skrifa, HintingInstance with the default AutoFallback engine) then auto-hints.
        opts.hinting = False
        font = subset.load_font(os.path.join(src, name), opts)
        sub = subset.Subsetter(opts)
        sub.populate(unicodes=unicodes(ranges))
        sub.subset(font)
        path = os.path.join(OUT, out)
        subset.save_font(font, path, opts)
        print(f"{out}: {os.path.getsize(os.path.join(src, name))} -> {os.path.getsize(path)} bytes, "
              f"{len(font.getBestCmap())} code points")
    for lic in LICENCES:
        shutil.copy(os.path.join(src, lic), os.path.join(OUT, lic))


if __name__ == "__main__":
    main()
