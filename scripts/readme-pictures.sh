#!/usr/bin/env bash
# Remake the README's pictures with `wrl render` itself (release build).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -p wrl
wrl=target/release/wrl
$wrl render fixtures/paper/figure5.wrl -o docs/figure5.png --size 1000x500 --samples 16
for name in primitives spot-light image-texture fog background-panorama inline text billboard; do
  $wrl render "fixtures/render/$name.wrl" -o "docs/render-$name.png" --size 320x240 --samples 16
done
$wrl render fixtures/render/text.wrl -o docs/render-text-texture-font.png --size 320x240 --samples 16 \
  --texture-font 20
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
$wrl mountain --colors -o "$tmp/mountain.wrl"
$wrl render "$tmp/mountain.wrl" -o docs/mountain.png --size 800x450 --samples 16

# glTF beside the original (README, glTF): both drawn by view3dscene through the peers'
# render.sh, the .glb written by `wrl convert` with the corpus as the loader's root. Needs
# ../shared (corpus and peers) and ImageMagick's `convert` (installed by the peers).
corpus=../shared/corpus
if [ -x ../shared/peers/render.sh ] && [ -d "$corpus" ] && command -v convert >/dev/null; then
  for pair in \
    "temple:create3000+titania/Library/Examples/Arcadia/stage/temple.wrl" \
    "beach:latheefth+FreeWRL/freewrl/tests/47.wrl" \
    "pixtex:bradenmcd+openvrml/models/pixtex1.wrl"; do
    name=${pair%%:*}
    file=$corpus/${pair#*:}
    $wrl convert "$file" -o "$tmp/$name.glb" --root "$corpus" 2>/dev/null || true
    ../shared/peers/render.sh "$file" "$tmp/$name.wrl.png" 400 300
    ../shared/peers/render.sh "$tmp/$name.glb" "$tmp/$name.glb.png" 400 300
    convert "$tmp/$name.wrl.png" -size 8x300 xc:white "$tmp/$name.glb.png" +append "docs/gltf-$name.png"
  done
else
  echo "readme-pictures: no ../shared peers or corpus, or no ImageMagick: the glTF pictures are kept as they are" >&2
fi
