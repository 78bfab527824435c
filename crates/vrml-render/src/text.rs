//! Text drawn as a texture font ([`TextGlyphs::TextureFont`]): the quads and glyph atlas of
//! `vrml_geometry::text::texture_font` in place of the outline triangles.

use crate::texture::{Texture, Textures};
use std::collections::HashMap;
use vrml_geometry::text::{FontStyle, Text, TextMesh, TextOptions};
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
        let (quads, atlas) = self.made.entry(node).or_insert_with(|| {
            let text = scene.node(node);
            let style = text
                .field("fontStyle")
                .and_then(|v| v.as_node())
                .map_or_else(FontStyle::default, |id| {
                    FontStyle::from_node(scene.node(id))
                });
            let made = vrml_geometry::text::texture_font(
                &Text::from_node(text),
                &style,
                pixels,
                &TextOptions::default(),
            );
            let mut atlas = Texture::new(made.atlas);
            (atlas.repeat_s, atlas.repeat_t) = (false, false);
            textures.list.push(atlas);
            (made.mesh, textures.list.len() - 1)
        });
        (quads, *atlas)
    }
}
