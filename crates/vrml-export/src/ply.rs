//! Binary little-endian PLY with vertex colours, for full-colour 3D printing.
//!
//! One `vertex` element (`float x y z`, `uchar red green blue`), one `face` element (`list
//! uchar int vertex_indices`, always 3) and, when the scene has IndexedLineSets, an `edge`
//! element (`int vertex1 vertex2`, the convention MeshLab and others read). PointSet points are
//! vertices that no face uses.
//!
//! Vertices are shared: each place of a Shape writes its mesh's vertices once, welded where
//! the position and the colour agree (a mesh keeps corners apart where their normals or texture
//! coordinates differ; PLY carries neither, so a Box prints as 8 vertices, closed, not as 24).
//!
//! The colour of a vertex: the geometry's Color node's (6.9), else the Material's diffuse
//! colour for faces and its emissive colour for lines and points (the colour they are drawn
//! in, 6.24, 6.36), else white (an unlit Shape, Table 4.5). Textures are not baked into the
//! colours: a textured Shape gets a warning saying so (glTF keeps textures).

use crate::place::{Place, Places};
use crate::{Error, Report};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::io::Write;
use vrml_geometry::{Mesh, Primitives, Tessellation};
use vrml_parser::Code;
use vrml_runtime::Scene;

/// Write every triangle of every Shape place, in world space, with a colour per vertex (the
/// Color node's, else the Material's diffuse colour, else white), as binary little-endian PLY.
/// Triangles and segments with a corner that is not finite in world space are left out (the
/// vertex is written as 0 0 0 and used by nothing), with a warning.
pub fn write_ply(
    scene: &Scene,
    tessellation: &Tessellation,
    out: &mut dyn Write,
) -> Result<Report, Error> {
    let mut report = Report::default();
    let welds: Vec<Option<Weld>> = {
        let mut welds: Vec<Option<Weld>> = vec![None; tessellation.meshes.len()];
        for instance in &tessellation.instances {
            let slot = &mut welds[instance.mesh.index()];
            if slot.is_none() {
                *slot = Some(Weld::new(&tessellation.meshes[instance.mesh.index()]));
            }
        }
        welds
    };
    let weld_of = |place: &Place| welds[place.instance.mesh.index()].as_ref().expect("welded");

    // The counts come first, in the header.
    let (mut vertices, mut faces, mut edges) = (0u64, 0u64, 0u64);
    let mut places = Places::new(tessellation, false);
    while let Some(place) = places.next() {
        vertices += weld_of(&place).first.len() as u64;
        faces += count(place.mesh.triangles(), |&t| place.triangle(t).is_some());
        edges += count(place.mesh.segments(), |&[a, b]| {
            place.good(a) && place.good(b)
        });
    }
    if vertices > i32::MAX as u64 || faces > u32::MAX as u64 || edges > u32::MAX as u64 {
        return Err(Error::TooBig(format!(
            "{vertices} vertices: this PLY writer's indices are 32-bit ints (at most {})",
            i32::MAX
        )));
    }
    let mut header = format!(
        "ply\nformat binary_little_endian 1.0\ncomment VRML97 in world space, written by wrl\n\
         element vertex {vertices}\nproperty float x\nproperty float y\nproperty float z\n\
         property uchar red\nproperty uchar green\nproperty uchar blue\n\
         element face {faces}\nproperty list uchar int vertex_indices\n"
    );
    if edges > 0 {
        header += &format!("element edge {edges}\nproperty int vertex1\nproperty int vertex2\n");
    }
    header += "end_header\n";
    out.write_all(header.as_bytes())?;

    // Vertices, place by place.
    let mut chunk = Chunk::new(out);
    let mut places = Places::new(tessellation, false);
    let mut warned = vec![false; tessellation.appearances.len()];
    while let Some(place) = places.next() {
        let (instance, mesh) = (place.instance, place.mesh);
        report.non_finite(scene, &place, "the faces and segments touching them are");
        let appearance = instance
            .appearance
            .map(|a| (a.index(), &tessellation.appearances[a.index()]));
        if let Some((i, a)) = appearance
            && a.texture.is_some()
            && !std::mem::replace(&mut warned[i], true)
        {
            report.warn(
                scene,
                a.node,
                &instance.path,
                Code::Texture,
                "PLY vertex colours do not carry the texture: the Shapes are written in their Color or Material colours (convert to .glb to keep textures)",
            );
        }
        let material = appearance.and_then(|(_, a)| a.material);
        let uniform = match (&mesh.primitives, material) {
            (_, None) => [1.0; 3],
            (Primitives::Triangles(_), Some(m)) => m.diffuse_color,
            (_, Some(m)) => m.emissive_color,
        };
        for &v in &weld_of(&place).first {
            let p = if place.good(v) {
                place.positions[v as usize]
            } else {
                [0.0; 3]
            };
            let c = mesh.colors.get(v as usize).copied().unwrap_or(uniform);
            let b = chunk.reserve(15);
            for (k, x) in p.iter().enumerate() {
                b[4 * k..4 * k + 4].copy_from_slice(&x.to_le_bytes());
            }
            b[12..15].copy_from_slice(&c.map(byte));
            chunk.flush_if_full()?;
        }
    }
    // Faces, then edges, with the same numbering.
    let mut places = Places::new(tessellation, false);
    let mut base = 0u32;
    while let Some(place) = places.next() {
        let weld = weld_of(&place);
        for &t in place.mesh.triangles() {
            if let Some(t) = place.triangle(t) {
                let b = chunk.reserve(13);
                b[0] = 3;
                for (k, v) in t.iter().enumerate() {
                    let i = base + weld.map[*v as usize];
                    b[1 + 4 * k..5 + 4 * k].copy_from_slice(&i.to_le_bytes());
                }
                chunk.flush_if_full()?;
            }
        }
        base += weld.first.len() as u32;
    }
    if edges > 0 {
        let mut places = Places::new(tessellation, false);
        let mut base = 0u32;
        while let Some(place) = places.next() {
            let weld = weld_of(&place);
            for &[a, c] in place.mesh.segments() {
                if place.good(a) && place.good(c) {
                    let b = chunk.reserve(8);
                    b[..4].copy_from_slice(&(base + weld.map[a as usize]).to_le_bytes());
                    b[4..].copy_from_slice(&(base + weld.map[c as usize]).to_le_bytes());
                    chunk.flush_if_full()?;
                }
            }
            base += weld.first.len() as u32;
        }
    }
    chunk.finish()?;
    Ok(report)
}

fn count<T>(items: &[T], keep: impl Fn(&T) -> bool) -> u64 {
    items.iter().filter(|t| keep(t)).count() as u64
}

/// A colour component in [0, 1] as a byte (out of range clamped, NaN as 0).
fn byte(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// A mesh's vertices welded by position and colour: what PLY writes of each place.
#[derive(Clone)]
struct Weld {
    /// For each vertex of the mesh, its welded vertex.
    map: Vec<u32>,
    /// For each welded vertex, the first mesh vertex that has it (the one written).
    first: Vec<u32>,
}

impl Weld {
    fn new(mesh: &Mesh) -> Weld {
        // Keyed by the bits, with -0 as 0; NaN never equals itself, so each stays apart (the
        // place warns about it).
        let bits = |x: f32| if x == 0.0 { 0 } else { x.to_bits() };
        let mut seen: HashMap<([u32; 3], [u8; 3]), u32, BuildHasherDefault<Fx>> =
            HashMap::with_capacity_and_hasher(mesh.positions.len(), Default::default());
        let mut map = Vec::with_capacity(mesh.positions.len());
        let mut first = Vec::new();
        for (v, p) in mesh.positions.iter().enumerate() {
            let colour = mesh.colors.get(v).map_or([0; 3], |c| c.map(byte));
            let next = first.len() as u32;
            let w = if p.iter().any(|x| x.is_nan()) {
                next
            } else {
                *seen.entry((p.map(bits), colour)).or_insert(next)
            };
            if w == next {
                first.push(v as u32);
            }
            map.push(w);
        }
        Weld { map, first }
    }
}

/// A small multiplicative hasher for the weld's integer keys (the standard SipHash costs more
/// than the rest of the PLY writer on a million vertices; the keys are not attacker-chosen in a
/// way that matters for a one-shot conversion).
#[derive(Default)]
struct Fx(u64);

impl Hasher for Fx {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u8(&mut self, n: u8) {
        self.write_u64(n as u64);
    }
    fn write_u32(&mut self, n: u32) {
        self.write_u64(n as u64);
    }
    fn write_u64(&mut self, n: u64) {
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_usize(&mut self, n: usize) {
        self.write_u64(n as u64);
    }
}

/// Bytes gathered before each write to the output.
pub(crate) struct Chunk<'w> {
    out: &'w mut dyn Write,
    bytes: Vec<u8>,
}

impl<'w> Chunk<'w> {
    const SIZE: usize = 64 << 10;

    pub fn new(out: &'w mut dyn Write) -> Chunk<'w> {
        Chunk {
            out,
            bytes: Vec::with_capacity(Self::SIZE + 64),
        }
    }

    /// `n` more bytes at the end, to fill in.
    pub fn reserve(&mut self, n: usize) -> &mut [u8] {
        let at = self.bytes.len();
        self.bytes.resize(at + n, 0);
        &mut self.bytes[at..]
    }

    pub fn flush_if_full(&mut self) -> std::io::Result<()> {
        if self.bytes.len() >= Self::SIZE {
            self.out.write_all(&self.bytes)?;
            self.bytes.clear();
        }
        Ok(())
    }

    pub fn finish(mut self) -> std::io::Result<()> {
        self.out.write_all(&self.bytes)?;
        self.bytes.clear();
        Ok(())
    }
}
