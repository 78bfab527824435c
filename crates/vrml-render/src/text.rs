//! Text drawn as a texture font ([`TextGlyphs::TextureFont`]): the quads and glyph atlas of
//! `vrml_geometry::text::texture_font` in place of the outline triangles.

use crate::texture::{Texture, Textures};
use std::collections::HashMap;
use vrml_geometry::text::{FontStyle, Text, TextMesh, TextOptions, TextureFont};
use vrml_runtime::{NodeId, Scene};

/// How Text glyphs are drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TextGlyphs {
    /// The spec's picture: the glyphs' outlines as triangles (`vrml_geometry::text`), sharp at
    /// any size.
    #[default]
    Outline,
    /// As view3dscene draws Text (Castle Game Engine's texture font): each glyph a bitmap
    /// hinted and rasterised at `pixels` per em (view3dscene: 20), magnified by the bilinear
    /// filter, blended by its coverage, laid out in whole bitmap pixels as Castle lays it out
    /// (`vrml_geometry::text::texture_font`, whose notes say where that departs from 6.20.3).
    /// The Appearance's texture is not drawn on such Text.
    TextureFont {
        /// Pixels per em of the glyph bitmaps.
        pixels: u32,
    },
}

/// The texture-font quads of each Text node, made once however often the node is used, with
/// the index of their atlas in the texture list.
#[derive(Default)]
pub(crate) struct TextureFonts {
    made: HashMap<NodeId, (TextMesh, usize)>,
    /// The font, its faces hinted and glyphs rasterised once for every Text.
    font: Option<TextureFont>,
}

impl TextureFonts {
    /// The quads of Text node `node` (its own coordinates) and the index of their atlas in
    /// `textures.list`. Text warnings are not repeated: the outline tessellation has reported
    /// them.
    pub fn get(
        &mut self,
        scene: &Scene,
        node: NodeId,
        pixels: u32,
        textures: &mut Textures,
    ) -> (&TextMesh, usize) {
        let font = self.font.get_or_insert_with(|| TextureFont::new(pixels));
        let (quads, atlas) = self.made.entry(node).or_insert_with(|| {
            let text = scene.node(node);
            let style = text
                .field("fontStyle")
                .and_then(|v| v.as_node())
                .map_or_else(FontStyle::default, |id| {
                    FontStyle::from_node(scene.node(id))
                });
            let made = font.layout(&Text::from_node(text), &style, &TextOptions::default());
            let mut atlas = Texture::new(made.atlas);
            (atlas.repeat_s, atlas.repeat_t) = (false, false);
            textures.list.push(atlas);
            (made.mesh, textures.list.len() - 1)
        });
        (quads, *atlas)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Options, TextGlyphs, render};

    fn picture(scene: &str, text: TextGlyphs) -> crate::Image {
        let scene = crate::tests::resolved(scene);
        let options = Options {
            width: 200,
            height: 100,
            samples: 1,
            text,
            ..Options::default()
        };
        render(&scene, &options).unwrap().image
    }

    /// Pixels that are not the black sky, how many of them are the full text colour, and
    /// their box [x0, y0, x1, y1].
    fn ink(image: &crate::Image) -> (usize, usize, [usize; 4]) {
        let w = image.width as usize;
        let mut b = [usize::MAX, usize::MAX, 0, 0];
        let (mut covered, mut full) = (0, 0);
        for (i, p) in image.rgb.chunks(3).enumerate() {
            if p.iter().any(|&c| c > 16) {
                covered += 1;
                let (x, y) = (i % w, i / w);
                b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
            }
            full += usize::from(p == [255, 255, 0]);
        }
        (covered, full, b)
    }

    const SCENE: &str = "#VRML V2.0 utf8
Viewpoint { position 0 0 3 }
DEF T Transform { translation -1.2 0 0 children Shape {
  appearance Appearance { material Material { diffuseColor 0 0 0 emissiveColor 1 1 0 } }
  geometry DEF W Text { string \"Wy\" fontStyle FontStyle { justify \"MIDDLE\" } } } }
Transform { translation 1.2 0 0 scale -1 1 1 children Shape {
  appearance Appearance { material Material { diffuseColor 0 0 0 emissiveColor 1 1 0 } }
  geometry USE W } }";

    #[test]
    fn texture_font_draws_blended_glyphs_where_the_outlines_are() {
        let outline = picture(SCENE, TextGlyphs::Outline);
        let font = picture(SCENE, TextGlyphs::TextureFont { pixels: 20 });
        assert_ne!(outline, font);
        let (outline_ink, _, outline_box) = ink(&outline);
        let (font_ink, full, font_box) = ink(&font);
        // The same words in about the same place, within four bitmap pixels (here two picture
        // pixels each): Castle's em is 20/19 of ours and its glyphs stand a pixel higher, so
        // capitals reach 0.84 of the size instead of 0.73; and thicker: the bitmaps blur over
        // about a pixel more than the aliased outlines cover.
        let apart = outline_box.iter().zip(font_box).map(|(a, b)| a.abs_diff(b));
        assert!(apart.max() <= Some(8), "{outline_box:?} and {font_box:?}");
        let ratio = font_ink as f64 / outline_ink as f64;
        assert!(
            (1.0..2.5).contains(&ratio),
            "{font_ink} against {outline_ink}"
        );
        // Blended by coverage: the glyphs' cores have the emissive colour, their edges fade.
        assert!(full > 0 && full < font_ink, "{full} of {font_ink}");
        // Both places of the USEd Text are drawn, the mirrored one too (Text is two-sided).
        let half = |image: &crate::Image, right: bool| {
            let w = image.width as usize;
            image
                .rgb
                .chunks(3)
                .enumerate()
                .filter(|(i, p)| ((i % w) >= w / 2) == right && p.iter().any(|&c| c > 16))
                .count()
        };
        let (left, right) = (half(&font, false), half(&font, true));
        assert!(
            left > 100 && left.abs_diff(right) * 20 < left,
            "{left} and {right}"
        );
    }
}
