#!/usr/bin/env python3
"""Writes fonts/*.ttf: the only fonts the web app ships (src/main.rs installs them).

egui's own `default_fonts` (Ubuntu-Light 362 KB + Hack 309 KB, whole) were a third of the
page's wasm. This keeps, of the same fonts, a few base blocks (Latin-1, basic Greek, punctuation,
super/subscripts) and every other character of the app's string literals (src/**/*.rs), plus,
from emoji-icon-font, the media/dingbat symbols egui and the app draw (⏵ ⏷ ⏸ ✔ ⚠ …), all
without TrueType hinting instructions (egui auto-hints). Committed output; rerun when the
test `every_character_of_the_apps_strings_has_a_glyph` names a character no font has:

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

# Every font keeps these blocks, whatever the app writes today: what a parameter file, a
# French word or a formula may need.
BASE = [
    (0x0020, 0x007E),  # ASCII
    (0x00A0, 0x00FF),  # Latin-1 supplement (French accents, ° µ ± × ÷)
    (0x0152, 0x0153), (0x0178, 0x0178),  # Œ œ Ÿ
    (0x0391, 0x03C9),  # basic Greek
    (0x2010, 0x2027), (0x2030, 0x203A),  # general punctuation (– — • … ′ ‹ ›)
    (0x2070, 0x209F),  # super- and subscripts
    (0x20AC, 0x20AC),  # €
    (0x2190, 0x2199),  # arrows ← ↑ → ↓ ↔ ↕ ↖ ↗ ↘ ↙
    (0x2212, 0x2212), (0x2248, 0x2248), (0x2260, 0x2265),  # − ≈ ≠ ≤ ≥
    (0xFFFD, 0xFFFD),  # replacement character
]
# egui's own widgets draw these (a submenu's ⏵, the arrow keys' names); media symbols.
EGUI = [(0x23F4, 0x23FA), (0x23EE, 0x23EF)]


def string_chars(source):
    """The characters of every string literal of a Rust source (as src/app/shell/fonts.rs
    reads them: line comments and char literals skipped)."""
    out, i, n, in_str, prev = [], 0, len(source), False, " "
    while i < n:
        c = source[i]
        if in_str:
            if c == "\\":
                i += 1
            elif c == '"':
                in_str = False
            else:
                out.append(c)
        elif source.startswith("//", i):
            j = source.find("\n", i)
            i = n if j < 0 else j
            c = "\n"
        elif c == "'" and not prev.isalnum():
            end = source[i + 1:i + 5].find("'")
            if end >= 0:
                i += end + 1
        elif c == '"':
            in_str = True
        prev = c
        i += 1
    return out


def app_chars():
    """Code points beyond ASCII in the page's string literals (src/**/*.rs but the CLI)."""
    found = set()
    cli = os.path.join(ROOT, "src", "bin", "kiteloop") + os.sep  # its text never reaches the page
    for path in glob.glob(os.path.join(ROOT, "src", "**", "*.rs"), recursive=True):
        if path.startswith(cli):
            continue
        with open(path, encoding="utf-8") as f:
            found.update(ord(c) for c in string_chars(f.read()) if ord(c) > 0x7E)
    return sorted(found)


USED = [(c, c) for c in app_chars()]
TEXT = BASE + USED
# The monospace font and the symbols font get the same characters: each is a fallback of the
# other family (src/app/shell/fonts.rs), and a font keeps only the ones it has.
MONO = BASE + USED
SYMBOLS = EGUI + USED + [
    (0x1F4BE, 0x1F4BE), (0x1F4CB, 0x1F4CB), (0x1F4F7, 0x1F4F7),  # 💾 📋 📷
    (0x1F50D, 0x1F50D), (0x1F517, 0x1F517),  # 🔍 🔗
]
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
