//! The binary buffer: its layout, computed before anything is written (the `.glb` header and
//! the JSON need every offset and the total length), then streamed piece by piece straight
//! from the meshes' own arrays. No second copy of the vertex data is ever made: values are
//! converted to little-endian bytes through one small reusable chunk.

use glam::{Mat3, Vec2};
use std::io::Write;

/// One piece of the buffer, which becomes one bufferView.
pub(super) enum Data<'a> {
    /// Positions or colours, written as they are.
    Vec3(&'a [[f32; 3]]),
    /// Positions with non-finite components: those are written as 0 (the writer has warned).
    FiniteVec3(&'a [[f32; 3]]),
    /// Normals that are not all of unit length: normalised on the way, a zero normal becomes
    /// +Z (the validator rejects non-unit normals).
    UnitVec3(&'a [[f32; 3]]),
    /// Colours outside [0, 1] clamped on the way.
    ClampedVec3(&'a [[f32; 3]]),
    /// VRML texture coordinates (t up) as glTF ones (v down): `(s, 1 - t)`, after `bake` when
    /// a TextureTransform could not be said with KHR_texture_transform.
    TexCoords(&'a [[f32; 2]], Option<Mat3>),
    /// Triangle or segment indices, flattened, as u16 or u32.
    Indices(&'a [u32], IndexWidth),
    /// An image file (PNG or JPEG), owned: images are small next to the meshes.
    Bytes(Vec<u8>),
}

/// How indices are stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum IndexWidth {
    U16,
    U32,
}

impl IndexWidth {
    /// The narrowest width for a mesh of `vertices` vertices: the largest value of each width
    /// is the primitive-restart value, which glTF forbids as an index.
    pub fn for_vertices(vertices: usize) -> IndexWidth {
        if vertices <= u16::MAX as usize {
            IndexWidth::U16
        } else {
            IndexWidth::U32
        }
    }

    pub fn bytes(self) -> u64 {
        match self {
            IndexWidth::U16 => 2,
            IndexWidth::U32 => 4,
        }
    }
}

impl Data<'_> {
    /// Its length in bytes (before padding).
    pub fn len(&self) -> u64 {
        match self {
            Data::Vec3(v) | Data::FiniteVec3(v) | Data::UnitVec3(v) | Data::ClampedVec3(v) => {
                v.len() as u64 * 12
            }
            Data::TexCoords(t, _) => t.len() as u64 * 8,
            Data::Indices(i, w) => i.len() as u64 * w.bytes(),
            Data::Bytes(b) => b.len() as u64,
        }
    }
}

/// The pieces, each at an offset that is a multiple of 4 (glTF 2.0, 3.6.2.4: accessors of
/// 4-byte components must be aligned; images need not be, but the next piece would be).
#[derive(Default)]
pub(super) struct Layout<'a> {
    pub pieces: Vec<(u64, Data<'a>)>,
    /// The total length, a multiple of 4.
    pub len: u64,
}

impl<'a> Layout<'a> {
    /// Add a piece; its offset and length.
    pub fn push(&mut self, data: Data<'a>) -> (u64, u64) {
        let offset = self.len;
        let len = data.len();
        self.len = align4(offset + len);
        self.pieces.push((offset, data));
        (offset, len)
    }

    /// Write every piece in order with its padding: exactly `self.len` bytes.
    pub fn write(&self, out: &mut dyn Write) -> std::io::Result<()> {
        let mut chunk = Vec::with_capacity(CHUNK + 16);
        let mut written = 0u64;
        for (offset, data) in &self.pieces {
            debug_assert_eq!(*offset, written);
            write_data(data, out, &mut chunk)?;
            let len = data.len();
            let padded = align4(len);
            out.write_all(&[0u8; 3][..(padded - len) as usize])?;
            written += padded;
        }
        Ok(())
    }
}

pub(super) fn align4(n: u64) -> u64 {
    n.div_ceil(4) * 4
}

/// Bytes gathered before each write.
const CHUNK: usize = 64 * 1024;

/// Convert `items` to bytes with `put` through `chunk`, writing whenever it is full.
fn stream<T>(
    items: &[T],
    out: &mut dyn Write,
    chunk: &mut Vec<u8>,
    put: impl Fn(&T, &mut Vec<u8>),
) -> std::io::Result<()> {
    let per = (CHUNK / (std::mem::size_of::<T>().max(1))).max(1);
    for part in items.chunks(per) {
        chunk.clear();
        for item in part {
            put(item, chunk);
        }
        out.write_all(chunk)?;
    }
    Ok(())
}

fn put3(v: [f32; 3], chunk: &mut Vec<u8>) {
    let mut b = [0u8; 12];
    b[0..4].copy_from_slice(&v[0].to_le_bytes());
    b[4..8].copy_from_slice(&v[1].to_le_bytes());
    b[8..12].copy_from_slice(&v[2].to_le_bytes());
    chunk.extend_from_slice(&b);
}

fn write_data(data: &Data, out: &mut dyn Write, chunk: &mut Vec<u8>) -> std::io::Result<()> {
    match data {
        // glTF is little-endian: on such a machine the arrays are their own bytes.
        #[cfg(target_endian = "little")]
        Data::Vec3(v) => out.write_all(bytemuck::cast_slice(v)),
        #[cfg(target_endian = "little")]
        Data::Indices(i, IndexWidth::U32) => out.write_all(bytemuck::cast_slice(i)),
        #[cfg(not(target_endian = "little"))]
        Data::Vec3(v) => stream(v, out, chunk, |p, c| put3(*p, c)),
        Data::FiniteVec3(v) => stream(v, out, chunk, |p, c| {
            put3(p.map(|x| if x.is_finite() { x } else { 0.0 }), c)
        }),
        Data::UnitVec3(v) => stream(v, out, chunk, |n, c| put3(unit(*n), c)),
        Data::ClampedVec3(v) => stream(v, out, chunk, |p, c| put3(p.map(clamp01), c)),
        Data::TexCoords(t, bake) => stream(t, out, chunk, |&[s, t], c| {
            let [u, v] = tex_coord([s, t], bake.as_ref());
            c.extend_from_slice(&u.to_le_bytes());
            c.extend_from_slice(&v.to_le_bytes());
        }),
        Data::Indices(i, IndexWidth::U16) => stream(i, out, chunk, |&i, c| {
            c.extend_from_slice(&(i as u16).to_le_bytes())
        }),
        #[cfg(not(target_endian = "little"))]
        Data::Indices(i, IndexWidth::U32) => {
            stream(i, out, chunk, |&i, c| c.extend_from_slice(&i.to_le_bytes()))
        }
        Data::Bytes(b) => out.write_all(b),
    }
}

/// A unit normal (glTF 3.7.2.1 requires them); a zero or non-finite one becomes +Z.
pub(super) fn unit(n: [f32; 3]) -> [f32; 3] {
    let v = glam::Vec3::from(n);
    let l = v.length();
    if l.is_finite() && l > 1e-20 {
        (v / l).to_array()
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// Whether a normal may be written as it is.
pub(super) fn is_unit(n: &[f32; 3]) -> bool {
    let l = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    (l - 1.0).abs() < 1e-4
}

pub(super) fn clamp01(x: f32) -> f32 {
    if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) }
}

/// A VRML texture coordinate as the glTF one: the VRML TextureTransform `bake` (in VRML's
/// (s, t) space) first when given, then `v = 1 - t` (VRML's t goes up the image, glTF's v
/// down it: 4.6.11.1 and glTF 3.7.2.1). Non-finite values become 0.
pub(super) fn tex_coord(st: [f32; 2], bake: Option<&Mat3>) -> [f32; 2] {
    let st = Vec2::from(st);
    let st = match bake {
        Some(m) => m.transform_point2(st),
        None => st,
    };
    let f = |x: f32| if x.is_finite() { x } else { 0.0 };
    [f(st.x), f(1.0 - st.y)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_are_aligned_and_padded() {
        let idx = [0u32, 1, 2];
        let pos = [[1.0f32, 2.0, 3.0]];
        let mut layout = Layout::default();
        assert_eq!(layout.push(Data::Indices(&idx, IndexWidth::U16)), (0, 6));
        assert_eq!(layout.push(Data::Vec3(&pos)), (8, 12));
        assert_eq!(layout.push(Data::Bytes(vec![7])), (20, 1));
        assert_eq!(layout.len, 24);
        let mut out = Vec::new();
        layout.write(&mut out).unwrap();
        assert_eq!(out.len(), 24);
        assert_eq!(&out[..8], &[0, 0, 1, 0, 2, 0, 0, 0]);
        assert_eq!(&out[8..12], &1.0f32.to_le_bytes());
        assert_eq!(&out[20..], &[7, 0, 0, 0]);
    }

    #[test]
    fn widths_leave_out_the_restart_value() {
        assert_eq!(IndexWidth::for_vertices(65535), IndexWidth::U16);
        assert_eq!(IndexWidth::for_vertices(65536), IndexWidth::U32);
    }

    #[test]
    fn t_goes_up_v_goes_down() {
        assert_eq!(tex_coord([0.25, 0.0], None), [0.25, 1.0]);
        assert_eq!(tex_coord([0.25, 1.0], None), [0.25, 0.0]);
        assert_eq!(tex_coord([f32::NAN, 0.5], None), [0.0, 0.5]);
        assert_eq!(unit([0.0, 0.0, 0.0]), [0.0, 0.0, 1.0]);
        assert_eq!(unit([0.0, 3.0, 0.0]), [0.0, 1.0, 0.0]);
    }
}
