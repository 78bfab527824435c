//! Meshes: one glTF mesh per geometry node and appearance it is drawn with (a USE'd Shape, or
//! two Shapes sharing a geometry with the same appearance, share it). Each vertex array is one
//! accessor, shared by every glTF mesh made from the same geometry; only the arrays some
//! primitive uses are written. Empty primitives are left out (glTF forbids them).

use super::buffer::{Data, IndexWidth, is_unit};
use super::document::{Attribute, Builder, MaterialKey, def_name};
use crate::Error;
use glam::Vec3;
use gltf_json as json;
use json::accessor::{ComponentType, Type};
use json::buffer::Target;
use json::mesh::{Mode, Semantic};
use json::validation::Checked::Valid;
use std::collections::BTreeMap;
use vrml_geometry::{AppearanceId, MeshId, Primitives};
use vrml_parser::Code;

impl<'a> Builder<'a> {
    /// The glTF mesh for geometry `id` drawn with `appearance`, made on first use; `None`
    /// when it draws nothing.
    pub fn mesh_for(
        &mut self,
        id: MeshId,
        appearance: Option<AppearanceId>,
    ) -> Result<Option<json::Index<json::Mesh>>, Error> {
        if let Some(&known) = self.meshes.get(&(id, appearance)) {
            return Ok(known);
        }
        let made = self.make_mesh(id, appearance)?;
        self.meshes.insert((id, appearance), made);
        Ok(made)
    }

    fn make_mesh(
        &mut self,
        id: MeshId,
        appearance: Option<AppearanceId>,
    ) -> Result<Option<json::Index<json::Mesh>>, Error> {
        let tessellation = self.tessellation;
        let mesh = &tessellation.meshes[id.index()];
        let n = mesh.positions.len();
        let (mode, indices): (Mode, Option<&'a [u32]>) = match &mesh.primitives {
            Primitives::Triangles(t) => (Mode::Triangles, Some(t.as_flattened())),
            Primitives::Lines(l) => (Mode::Lines, Some(l.as_flattened())),
            Primitives::Points => (Mode::Points, None),
        };
        if n == 0 || indices.is_some_and(|i| i.is_empty()) {
            return Ok(None); // nothing to draw: an empty primitive is invalid glTF
        }
        if n >= u32::MAX as usize {
            return Err(Error::TooBig(format!(
                "{n} vertices in one mesh: glTF indices are at most 32 bits"
            )));
        }
        // The largest index first (a pass the compiler vectorises), the culprit only if needed.
        let too_big =
            indices.is_some_and(|i| i.iter().copied().max().is_some_and(|m| m as usize >= n));
        if let Some(bad) = indices
            .filter(|_| too_big)
            .and_then(|i| i.iter().find(|&&i| i as usize >= n))
        {
            self.warn(
                mesh.node,
                "",
                Code::Geometry,
                format!("index {bad} is past the {n} vertices; the geometry is not converted"),
            );
            return Ok(None);
        }
        let lines = mode != Mode::Triangles;
        let textured = if lines {
            None
        } else {
            appearance.and_then(|a| self.look(a).texture)
        };
        let textured = textured.filter(|_| mesh.tex_coords.len() == n);
        // Table 4.6: an RGB(A) texture replaces the Color node's colours; an intensity texture
        // modulates them.
        let colors = mesh.colors.len() == n && textured.is_none_or(|t| t.components < 3);
        if !mesh.colors.is_empty() && mesh.colors.len() != n {
            self.warn(
                mesh.node,
                "color",
                Code::Geometry,
                "not one colour per vertex; not converted",
            );
        }

        let mut attributes = BTreeMap::new();
        attributes.insert(Valid(Semantic::Positions), self.positions(id)?);
        if !lines && mesh.normals.len() == n {
            attributes.insert(Valid(Semantic::Normals), self.normals(id)?);
        }
        if colors {
            attributes.insert(Valid(Semantic::Colors(0)), self.colors(id)?);
        }
        if let Some(t) = textured {
            let bake = t.bake.map(|m| (appearance, m));
            attributes.insert(Valid(Semantic::TexCoords(0)), self.tex_coords(id, bake)?);
        }
        let indices = match indices {
            Some(i) => Some(self.indices(id, i, n)?),
            None => None,
        };
        let material = self.material(MaterialKey {
            appearance,
            unlit_lines: lines,
            double_sided: !mesh.solid,
            colors,
        });
        let node = self.scene.node(mesh.node);
        let primitive = json::mesh::Primitive {
            attributes,
            extensions: None,
            extras: Default::default(),
            indices,
            material: Some(material),
            mode: Valid(mode),
            targets: None,
        };
        Ok(Some(self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(def_name(self.scene, mesh.node).unwrap_or(node.type_name().to_string())),
            primitives: vec![primitive],
            weights: None,
        })))
    }

    /// The accessor of `attribute` of mesh `id`, made once with `make`.
    fn cached(
        &mut self,
        key: (MeshId, Attribute),
        make: impl FnOnce(&mut Self) -> Result<json::Index<json::Accessor>, Error>,
    ) -> Result<json::Index<json::Accessor>, Error> {
        if let Some(Some(known)) = self.accessors.get(&key) {
            return Ok(*known);
        }
        let made = make(self)?;
        self.accessors.insert(key, Some(made));
        Ok(made)
    }

    /// POSITION, with the min and max glTF requires; non-finite components are written as 0,
    /// with a warning.
    fn positions(&mut self, id: MeshId) -> Result<json::Index<json::Accessor>, Error> {
        self.cached((id, Attribute::Position), |b| {
            let mesh = &b.tessellation.meshes[id.index()];
            let p = &mesh.positions;
            // One branch-free pass: min, max, and `x * 0` summed, which is NaN as soon as one
            // component is NaN or infinite.
            let (mut lo, mut hi, mut poison) = (
                Vec3::splat(f32::INFINITY),
                Vec3::splat(f32::NEG_INFINITY),
                Vec3::ZERO,
            );
            for &v in p {
                let v = Vec3::from(v);
                lo = lo.min(v);
                hi = hi.max(v);
                poison += v * 0.0;
            }
            let finite = poison == Vec3::ZERO;
            if !finite {
                (lo, hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
                for &v in p {
                    let v = Vec3::from(v.map(|x| if x.is_finite() { x } else { 0.0 }));
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
            let (lo, hi) = (lo.to_array(), hi.to_array());
            let data = if finite {
                Data::Vec3(p)
            } else {
                b.warn(
                    mesh.node,
                    "",
                    Code::Geometry,
                    "coordinates that are not finite numbers are written as 0",
                );
                Data::FiniteVec3(p)
            };
            let n = p.len();
            b.accessor(
                data,
                n,
                Type::Vec3,
                ComponentType::F32,
                Target::ArrayBuffer,
                Some((lo, hi)),
            )
        })
    }

    fn normals(&mut self, id: MeshId) -> Result<json::Index<json::Accessor>, Error> {
        self.cached((id, Attribute::Normal), |b| {
            let v = &b.tessellation.meshes[id.index()].normals;
            let data = if v.iter().all(is_unit) {
                Data::Vec3(v)
            } else {
                Data::UnitVec3(v)
            };
            b.accessor(
                data,
                v.len(),
                Type::Vec3,
                ComponentType::F32,
                Target::ArrayBuffer,
                None,
            )
        })
    }

    fn colors(&mut self, id: MeshId) -> Result<json::Index<json::Accessor>, Error> {
        self.cached((id, Attribute::Color), |b| {
            let v = &b.tessellation.meshes[id.index()].colors;
            let inside = v.iter().flatten().all(|c| (0.0..=1.0).contains(c));
            let data = if inside {
                Data::Vec3(v)
            } else {
                Data::ClampedVec3(v)
            };
            b.accessor(
                data,
                v.len(),
                Type::Vec3,
                ComponentType::F32,
                Target::ArrayBuffer,
                None,
            )
        })
    }

    /// TEXCOORD_0: plain, or with `bake` (an appearance and its VRML texture matrix) applied.
    fn tex_coords(
        &mut self,
        id: MeshId,
        bake: Option<(Option<AppearanceId>, glam::Mat3)>,
    ) -> Result<json::Index<json::Accessor>, Error> {
        let key = (id, Attribute::TexCoord(bake.and_then(|b| b.0)));
        self.cached(key, |b| {
            let t = &b.tessellation.meshes[id.index()].tex_coords;
            let data = Data::TexCoords(t, bake.map(|b| b.1));
            b.accessor(
                data,
                t.len(),
                Type::Vec2,
                ComponentType::F32,
                Target::ArrayBuffer,
                None,
            )
        })
    }

    fn indices(
        &mut self,
        id: MeshId,
        indices: &'a [u32],
        vertices: usize,
    ) -> Result<json::Index<json::Accessor>, Error> {
        self.cached((id, Attribute::Indices), |b| {
            let width = IndexWidth::for_vertices(vertices);
            let component = match width {
                IndexWidth::U16 => ComponentType::U16,
                IndexWidth::U32 => ComponentType::U32,
            };
            let data = Data::Indices(indices, width);
            b.accessor(
                data,
                indices.len(),
                Type::Scalar,
                component,
                Target::ElementArrayBuffer,
                None,
            )
        })
    }
}
