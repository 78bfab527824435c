//! The document being built: the glTF JSON (`gltf_json::Root`), the buffer's [`Layout`], the
//! caches that make each mesh, material, texture and accessor once, and the warnings.

use super::buffer::{Data, Layout};
use super::texture::Look;
use crate::{Error, Options};
use gltf_json as json;
use json::validation::Checked::Valid;
use std::collections::HashMap;
use std::fmt::Display;
use vrml_geometry::{AppearanceId, MeshId, Tessellation};
use vrml_parser::{Code, Severity};
use vrml_runtime::{Diagnostic, NodeId, Scene};

/// Which vertex array an accessor holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Attribute {
    Position,
    Normal,
    Color,
    /// Texture coordinates as they are (`None`), or with the TextureTransform of that
    /// appearance baked in.
    TexCoord(Option<AppearanceId>),
    Indices,
}

/// What picks a material: the appearance, the kind of primitive, and the mesh's properties
/// that glTF puts on the material.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct MaterialKey {
    pub appearance: Option<AppearanceId>,
    /// Lines and points are unlit (6.24, 6.36).
    pub unlit_lines: bool,
    /// `solid FALSE`.
    pub double_sided: bool,
    /// The mesh has colours that replace the diffuse colour (6.9, Table 4.6).
    pub colors: bool,
}

pub(super) struct Builder<'a> {
    pub scene: &'a Scene,
    pub tessellation: &'a Tessellation,
    pub options: &'a Options<'a>,
    pub root: json::Root,
    pub layout: Layout<'a>,
    pub warnings: Vec<Diagnostic>,
    pub accessors: HashMap<(MeshId, Attribute), Option<json::Index<json::Accessor>>>,
    pub meshes: HashMap<(MeshId, Option<AppearanceId>), Option<json::Index<json::Mesh>>>,
    pub materials: HashMap<MaterialKey, json::Index<json::Material>>,
    /// Each appearance's texture, read once (`None` until first asked).
    pub looks: Vec<Option<Look>>,
    /// Each texture node's glTF texture (or `None` when it could not be read), read once.
    pub textures: HashMap<NodeId, Option<(json::Index<json::Texture>, u8)>>,
    pub samplers: HashMap<(bool, bool), json::Index<json::texture::Sampler>>,
}

impl<'a> Builder<'a> {
    pub fn new(scene: &'a Scene, tessellation: &'a Tessellation, options: &'a Options) -> Self {
        Builder {
            scene,
            tessellation,
            options,
            root: json::Root {
                asset: json::Asset {
                    generator: Some(format!("wrl {}", env!("CARGO_PKG_VERSION"))),
                    ..Default::default()
                },
                ..Default::default()
            },
            layout: Layout::default(),
            warnings: Vec::new(),
            accessors: HashMap::new(),
            meshes: HashMap::new(),
            materials: HashMap::new(),
            looks: vec![None; tessellation.appearances.len()],
            textures: HashMap::new(),
            samplers: HashMap::new(),
        }
    }

    /// Warn about field `field` of node `id` (`Type "DEF": field: message`, at the node).
    pub fn warn(&mut self, id: NodeId, field: &str, code: Code, message: impl Display) {
        let node = self.scene.node(id);
        let name = node.label();
        let message = if field.is_empty() {
            format!("{name}: {message}")
        } else {
            format!("{name}: {field}: {message}")
        };
        self.warnings.push(Diagnostic {
            severity: Severity::Warning,
            code,
            message,
            location: node.location().unwrap_or_default(),
            labels: Vec::new(),
        });
    }

    /// Name an extension as used (once).
    pub fn use_extension(&mut self, name: &str) {
        if !self.root.extensions_used.iter().any(|e| e == name) {
            self.root.extensions_used.push(name.to_string());
        }
    }

    /// Put `data` in the buffer behind a bufferView and an accessor of `count` elements.
    #[allow(clippy::too_many_arguments)]
    pub fn accessor(
        &mut self,
        data: Data<'a>,
        count: usize,
        type_: json::accessor::Type,
        component: json::accessor::ComponentType,
        target: json::buffer::Target,
        bounds: Option<([f32; 3], [f32; 3])>,
    ) -> Result<json::Index<json::Accessor>, Error> {
        let view = self.buffer_view(data, Some(target))?;
        Ok(self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: count.into(),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min: bounds.map(|b| json::Value::from(b.0.to_vec())),
            max: bounds.map(|b| json::Value::from(b.1.to_vec())),
            name: None,
            normalized: false,
            sparse: None,
        }))
    }

    /// Put `data` in the buffer behind a bufferView (with `target` for vertex and index data,
    /// none for images); [`Error::TooBig`] once the buffer passes what a .glb can hold.
    pub fn buffer_view(
        &mut self,
        data: Data<'a>,
        target: Option<json::buffer::Target>,
    ) -> Result<json::Index<json::buffer::View>, Error> {
        let (offset, len) = self.layout.push(data);
        if self.layout.len > super::MAX_BUFFER {
            return Err(Error::TooBig(format!(
                "the glTF buffer would pass {} bytes, the most a .glb can hold",
                super::MAX_BUFFER
            )));
        }
        Ok(self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: len.into(),
            byte_offset: (offset > 0).then_some(offset.into()),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        }))
    }
}

/// A node's name for glTF: its DEF name.
pub(super) fn def_name(scene: &Scene, id: NodeId) -> Option<String> {
    scene.node(id).def_name().map(str::to_string)
}
