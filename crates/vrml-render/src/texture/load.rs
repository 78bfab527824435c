//! Texture nodes into decoded textures, once per node (a USE'd texture is decoded once):
//! ImageTexture through the sandboxed [`Loader`], PixelTexture from its SFImage.

use super::{Texture, decode};
use std::collections::HashMap;
use vrml_geometry::TextureSource;
use vrml_runtime::{Image, Loader, Node, NodeId, Scene};

/// The textures of one render, decoded on first use.
pub(crate) struct Textures<'a> {
    pub loader: Option<&'a dyn Loader>,
    pub max_pixels: u64,
    /// Each texture node's index into `list`, or `None` when it gives no texture.
    by_node: HashMap<NodeId, Option<usize>>,
    pub list: Vec<Texture>,
}

impl<'a> Textures<'a> {
    pub fn new(loader: Option<&'a dyn Loader>, max_pixels: u64) -> Self {
        Textures {
            loader,
            max_pixels,
            by_node: HashMap::new(),
            list: Vec::new(),
        }
    }

    /// The decoded image of `texture` of `scene` (its relative URLs resolved against the
    /// location of the file it is written in, [`crate::base_location`]), or `None` with a
    /// warning when it cannot be had: the shape is then drawn untextured (6.22: an
    /// ImageTexture that loads nothing disables texturing).
    pub fn get(
        &mut self,
        scene: &Scene,
        texture: &vrml_geometry::Texture,
        options: &crate::Options,
        report: &mut dyn FnMut(&Node, String),
    ) -> Option<usize> {
        let key = texture.node;
        if let Some(&known) = self.by_node.get(&key) {
            return known;
        }
        let node = scene.node(texture.node);
        let location = crate::base_location(node, options);
        let decoded = match &texture.source {
            TextureSource::Image { url } => self.image(
                node,
                (url, location),
                ("ImageTexture url", "the shape is drawn untextured"),
                report,
            ),
            TextureSource::Pixel(image) => pixel_texture(image),
            TextureSource::Movie { .. } => {
                report(
                    node,
                    "MovieTexture is not drawn (no movie decoder); the shape is drawn untextured"
                        .into(),
                );
                None
            }
        };
        let index = decoded.map(|mut t| {
            t.repeat_s = texture.repeat_s;
            t.repeat_t = texture.repeat_t;
            self.list.push(t);
            self.list.len() - 1
        });
        self.by_node.insert(key, index);
        index
    }

    /// The image of the first of `urls` (relative to `location`) that loads and decodes
    /// (4.5.2); a warning naming the field (`what`), every URL tried and why each failed, and
    /// what follows (`otherwise`) when none does.
    pub fn image(
        &self,
        node: &Node,
        (urls, location): (&[String], &str),
        (what, otherwise): (&str, &str),
        report: &mut dyn FnMut(&Node, String),
    ) -> Option<Texture> {
        let Some(loader) = self.loader else {
            report(
                node,
                format!(
                    "{what} {}: no loader was given, so no file is read; {otherwise}",
                    quoted(urls)
                ),
            );
            return None;
        };
        let mut reasons = Vec::new();
        for url in urls {
            match loader.load(location, url) {
                Ok(loaded) => match decode(&loaded.bytes, self.max_pixels) {
                    Ok(texture) => return Some(texture),
                    Err(why) => reasons.push(format!("`{url}`: {why}")),
                },
                Err(e) => reasons.push(e.to_string()),
            }
        }
        report(
            node,
            format!(
                "{what}: no image could be read ({}); {otherwise}",
                reasons.join("; ")
            ),
        );
        None
    }
}

fn quoted(urls: &[String]) -> String {
    let list: Vec<String> = urls.iter().map(|u| format!("\"{u}\"")).collect();
    format!("[{}]", list.join(", "))
}

/// A PixelTexture's SFImage (5.5): bottom row first, each pixel one integer with its
/// components from the high byte down. `0 0 0` is no texture (6.33).
pub(crate) fn pixel_texture(image: &Image) -> Option<Texture> {
    let components = image.components;
    if image.width == 0 || image.height == 0 || !(1..=4).contains(&components) {
        return None;
    }
    let mut texels: Vec<[u8; 4]> = image
        .pixels
        .iter()
        .map(|&p| {
            let b = |i: u32| (p >> (8 * (components - 1 - i))) as u8;
            match components {
                1 => [b(0), b(0), b(0), 255],
                2 => [b(0), b(0), b(0), b(1)],
                3 => [b(0), b(1), b(2), 255],
                _ => [b(0), b(1), b(2), b(3)],
            }
        })
        .collect();
    // The resolver checks the pixel count; a short list would leave black texels, no panic.
    texels.resize(image.width as usize * image.height as usize, [0, 0, 0, 255]);
    Some(Texture {
        width: image.width,
        height: image.height,
        components: components as u8,
        texels,
        repeat_s: true,
        repeat_t: true,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_texture_unpacks_each_component_count() {
        let image = |components, pixels: Vec<u32>| Image {
            width: pixels.len() as u32,
            height: 1,
            components,
            pixels,
        };
        let t = pixel_texture(&image(1, vec![0x80])).unwrap();
        assert_eq!((t.components, t.texels[0]), (1, [0x80, 0x80, 0x80, 255]));
        let t = pixel_texture(&image(2, vec![0x80FF])).unwrap();
        assert_eq!(t.texels[0], [0x80, 0x80, 0x80, 0xFF]);
        let t = pixel_texture(&image(3, vec![0xFF8000])).unwrap();
        assert_eq!(t.texels[0], [0xFF, 0x80, 0, 255]);
        let t = pixel_texture(&image(4, vec![0xFF800040])).unwrap();
        assert_eq!(t.texels[0], [0xFF, 0x80, 0, 0x40]);
        assert!(pixel_texture(&Image::default()).is_none());
    }
}
