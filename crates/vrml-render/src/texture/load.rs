//! Texture nodes into decoded textures, once per node (a USE'd texture is decoded once):
//! ImageTexture through the sandboxed [`Loader`], PixelTexture from its SFImage.

use super::Texture;
use std::collections::HashMap;
use vrml_geometry::TextureSource;
use vrml_geometry::image;
use vrml_runtime::{Loader, Node, NodeId, Scene};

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
            TextureSource::Pixel(pixels) => image::pixel_texture(pixels).map(Texture::new),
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
                Ok(loaded) => match image::decode(&loaded.bytes, self.max_pixels) {
                    Ok(decoded) => return Some(Texture::new(decoded)),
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
