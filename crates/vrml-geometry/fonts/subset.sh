#!/bin/sh
# Regenerates the bundled font subsets in this folder from the DejaVu 2.37 fonts of Debian's
# fonts-dejavu-core (Serif, Sans, Sans Mono; plain and bold) and fonts-dejavu-extra (their italic
# and oblique faces), with pyftsubset from fonttools (PyPI `fonttools`; these files were made with
# fonttools 4.69.1 from Debian's 2.37-6 packages).
#
#   apt-get install fonts-dejavu-core fonts-dejavu-extra && pip install fonttools
#   sh crates/vrml-geometry/fonts/subset.sh
#
# What is kept: the outlines (glyf, loca), advances (hmtx, hhea), metrics (OS/2, head), the
# character map, the names, and the TrueType hinting (fpgm, prep, cvt, the glyphs' instructions:
# the renderer's texture-font Text rasterises glyphs at 20 pixels, vrml-render `TextGlyphs`).
# What is dropped: kerning and the OpenType layout tables (6.20.3: "characters are advanced according
# to their natural advance width"; no shaping), glyph names, and every character outside the
# ranges below. The ranges cover ISO 8859-1 (which Table 7.1 requires every browser to display),
# Latin Extended-A (Central and Northern European languages), Greek, basic Cyrillic, the common
# punctuation (dashes, quotes, ellipsis, bullet, per mille), the euro sign, the trade mark sign,
# arrows and the minus sign, plus U+FFFD. The Bitstream Vera licence allows modified copies as long
# as they are not named "Bitstream" or "Vera" (nor "Arev" or "Tavmjong Bah" for the Arev glyphs):
# these keep the DejaVu names.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=${DEJAVU_DIR:-/usr/share/fonts/truetype/dejavu}
unicodes="U+0020-007E,U+00A0-017F,U+0192,U+02C6-02DD,U+0370-03FF,U+0400-045F,U+2010-2027,U+2030-203A,U+2044,U+20AC,U+2122,U+2190-2195,U+2212,U+FFFD"
for face in DejaVuSerif DejaVuSerif-Bold DejaVuSerif-Italic DejaVuSerif-BoldItalic \
    DejaVuSans DejaVuSans-Bold DejaVuSans-Oblique DejaVuSans-BoldOblique \
    DejaVuSansMono DejaVuSansMono-Bold DejaVuSansMono-Oblique DejaVuSansMono-BoldOblique; do
    pyftsubset "$src/$face.ttf" --unicodes="$unicodes" --layout-features='' \
        --no-glyph-names --drop-tables+=GSUB,GPOS,GDEF,kern,FFTM,MATH,gasp \
        --output-file="$here/$face.ttf"
done
ls -l "$here"/*.ttf
