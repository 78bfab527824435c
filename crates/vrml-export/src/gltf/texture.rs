//! Textures, embedded in the buffer: ImageTexture files read through [`Options::loader`]
//! (PNG and JPEG bytes as they are, recognised by their first bytes; GIF decoded and written
//! as PNG; anything else, or a file that cannot be read, is a warning and the shape is
//! untextured, 6.22; the component count that picks the material mapping is
//! `vrml_geometry::image`'s, as in the renderer), PixelTexture written as PNG (its SFImage is bottom row first with the
//! components from the high byte, 5.5; glTF images are top row first), `repeatS` / `repeatT`
//! as the sampler's wrap modes, and TextureTransform (6.49) as `KHR_texture_transform`.
//!
//! TextureTransform: VRML computes `Tc' = -C × S × R × C × T × Tc` in (s, t) space, t up;
//! the extension computes `uv' = Offset × Rotation × Scale × uv` in (u, v) space, v down. With
//! the flip `F: (s, t) ↦ (s, 1 - t)` the glTF matrix must be `F × M × F`, whose linear part is
//! `S × R(-θ)`: scale *after* rotation, while the extension scales *before* rotating. The two
//! agree when the scale is uniform or the rotation a multiple of a half turn; otherwise (a
//! non-uniform scale with a rotation, which the extension cannot say) the transform is baked
//! into a texture-coordinate accessor of its own for that mesh and appearance, exactly.
//!
//! [`Options::loader`]: crate::Options::loader

use super::document::Builder;
use glam::{Mat3, Vec2, Vec3};
use gltf_json as json;
use json::texture::{MagFilter, MinFilter, WrappingMode};
use json::validation::Checked::Valid;
use vrml_geometry::image::{self, Format, TextureImage};
use vrml_geometry::{AppearanceId, TextureSource, TextureTransform};
use vrml_parser::Code;
use vrml_runtime::{Image, NodeId};

/// What an appearance's texture becomes.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Look {
    pub texture: Option<Textured>,
}

/// A texture that could be embedded.
#[derive(Clone, Copy, Debug)]
pub(super) struct Textured {
    pub index: json::Index<json::Texture>,
    /// 1 intensity, 2 intensity + alpha, 3 RGB, 4 RGBA (4.6.11.2): picks the row of Tables
    /// 4.5 and 4.6 (an RGB texture replaces the diffuse colour, an intensity one scales it).
    pub components: u8,
    /// The TextureTransform as the extension's values, when it can be said so.
    pub transform: Option<Extension>,
    /// The TextureTransform's VRML matrix, when it must be baked into the coordinates.
    pub bake: Option<Mat3>,
}

/// `KHR_texture_transform`'s values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extension {
    /// `offset`.
    pub offset: [f32; 2],
    /// `rotation`, radians.
    pub rotation: f32,
    /// `scale`.
    pub scale: [f32; 2],
}

/// How a VRML TextureTransform is carried to glTF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Carried {
    /// It changes nothing.
    Identity,
    /// As `KHR_texture_transform`.
    Extension(Extension),
    /// Baked into the texture coordinates (the VRML matrix, in (s, t) space).
    Baked(Mat3),
}

/// The glTF form of a VRML TextureTransform (see the module documentation).
pub fn carry(transform: &TextureTransform) -> Carried {
    let m = transform.matrix();
    if !m.is_finite() {
        return Carried::Identity;
    }
    if m.abs_diff_eq(Mat3::IDENTITY, 1e-7) {
        return Carried::Identity;
    }
    // F: (u, v) ↦ (u, 1 - v), its own inverse.
    let f = Mat3::from_cols(Vec3::X, -Vec3::Y, Vec3::new(0.0, 1.0, 1.0));
    let g = f * m * f;
    let c0 = g.x_axis.truncate();
    let c1 = g.y_axis.truncate();
    let offset = g.z_axis.truncate();
    let sx = c0.length();
    if sx > 1e-12 {
        // g's linear part as R(phi) × diag(sx, sy), R counterclockwise in (u, v).
        let phi = c0.y.atan2(c0.x);
        let e1 = Vec2::new(-phi.sin(), phi.cos());
        let sy = c1.dot(e1);
        if (c1 - e1 * sy).length() <= 1e-5 * c1.length().max(1.0) {
            // The extension's rotation matrix is [cos r, sin r; -sin r, cos r] (rows), which
            // is R(-r): r = -phi.
            return Carried::Extension(Extension {
                offset: offset.to_array(),
                rotation: -phi + 0.0, // never -0
                scale: [sx, sy],
            });
        }
    }
    Carried::Baked(m)
}

impl Builder<'_> {
    /// The texture of appearance `a`, read on first use.
    pub fn look(&mut self, a: AppearanceId) -> Look {
        if let Some(known) = self.looks[a.index()] {
            return known;
        }
        let appearance = &self.tessellation.appearances[a.index()];
        let texture = appearance.texture.as_ref().and_then(|t| {
            let (index, components) = self.texture(t)?;
            let (transform, bake) = match appearance.texture_transform.as_ref().map(carry) {
                Some(Carried::Extension(e)) => (Some(e), None),
                Some(Carried::Baked(m)) => (None, Some(m)),
                _ => (None, None),
            };
            Some(Textured {
                index,
                components,
                transform,
                bake,
            })
        });
        let look = Look { texture };
        self.looks[a.index()] = Some(look);
        look
    }

    /// The glTF texture of a texture node, read once: its index and component count.
    fn texture(&mut self, t: &vrml_geometry::Texture) -> Option<(json::Index<json::Texture>, u8)> {
        if let Some(&known) = self.textures.get(&t.node) {
            return known;
        }
        let image = match &t.source {
            TextureSource::Image { url } => self.image_file(t.node, url),
            TextureSource::Pixel(pixels) => pixel_texture(pixels),
            TextureSource::Movie { .. } => {
                self.warn(
                    t.node,
                    "url",
                    Code::Texture,
                    "MovieTexture is not converted (glTF has no movies); the shape is untextured",
                );
                None
            }
        };
        let made = image.and_then(|image| {
            // Past the size a .glb can hold, the conversion fails as a whole (mod.rs).
            let view = self
                .buffer_view(super::buffer::Data::Bytes(image.bytes), None)
                .ok()?;
            let source = self.root.push(json::Image {
                buffer_view: Some(view),
                mime_type: Some(json::image::MimeType(image.mime.to_string())),
                name: super::document::def_name(self.scene, t.node),
                uri: None,
                extensions: None,
                extras: Default::default(),
            });
            let sampler = self.sampler(t.repeat_s, t.repeat_t);
            let texture = self.root.push(json::Texture {
                name: super::document::def_name(self.scene, t.node),
                sampler: Some(sampler),
                source,
                extensions: None,
                extras: Default::default(),
            });
            Some((texture, image.components))
        });
        self.textures.insert(t.node, made);
        made
    }

    fn sampler(&mut self, repeat_s: bool, repeat_t: bool) -> json::Index<json::texture::Sampler> {
        if let Some(&s) = self.samplers.get(&(repeat_s, repeat_t)) {
            return s;
        }
        let wrap = |repeat: bool| {
            Valid(if repeat {
                WrappingMode::Repeat
            } else {
                WrappingMode::ClampToEdge
            })
        };
        let s = self.root.push(json::texture::Sampler {
            mag_filter: Some(Valid(MagFilter::Linear)),
            min_filter: Some(Valid(MinFilter::LinearMipmapLinear)),
            wrap_s: wrap(repeat_s),
            wrap_t: wrap(repeat_t),
            ..Default::default()
        });
        self.samplers.insert((repeat_s, repeat_t), s);
        s
    }

    /// The first of `urls` that loads and is an image glTF can carry (4.5.2); a warning
    /// naming every URL tried and why when none is.
    fn image_file(&mut self, node: NodeId, urls: &[String]) -> Option<Encoded> {
        let Some(loader) = self.options.loader else {
            self.warn(
                node,
                "url",
                Code::Texture,
                format!(
                    "{}: no loader was given, so no file is read; the shape is untextured",
                    quoted(urls)
                ),
            );
            return None;
        };
        let mut reasons = Vec::new();
        for url in urls {
            match loader.load(self.options.location, url) {
                Ok(loaded) => match encoded(loaded.bytes, self.options.max_texture_pixels) {
                    Ok(image) => return Some(image),
                    Err(why) => reasons.push(format!("`{url}`: {why}")),
                },
                Err(e) => reasons.push(e.to_string()),
            }
        }
        self.warn(
            node,
            "url",
            Code::Texture,
            format!(
                "no image could be embedded ({}); the shape is untextured",
                reasons.join("; ")
            ),
        );
        None
    }
}

/// An image ready to embed.
struct Encoded {
    bytes: Vec<u8>,
    mime: &'static str,
    components: u8,
}

fn quoted(urls: &[String]) -> String {
    let list: Vec<String> = urls.iter().map(|u| format!("\"{u}\"")).collect();
    format!("[{}]", list.join(", "))
}

/// A file's bytes as an image glTF carries: PNG and JPEG as they are, GIF (which glTF does not
/// take) decoded and written as PNG. The component count is `vrml_geometry::image`'s, the one
/// the renderer draws with.
fn encoded(bytes: Vec<u8>, max_pixels: u64) -> Result<Encoded, String> {
    if Format::of(&bytes) == Some(Format::Gif) {
        let decoded = image::decode(&bytes, max_pixels)?;
        return Ok(Encoded {
            bytes: png_of(&decoded)?,
            mime: "image/png",
            components: decoded.components,
        });
    }
    let header = image::header(&bytes, max_pixels)?;
    Ok(Encoded {
        bytes,
        mime: header.format.mime(),
        components: header.components,
    })
}

/// A decoded image as a PNG file of its component count: rows top first (texture space is
/// bottom row first, 4.6.11.1; glTF images top first), intensity as grey.
fn png_of(image: &TextureImage) -> Result<Vec<u8>, String> {
    let (color, channels): (png::ColorType, &[usize]) = match image.components {
        1 => (png::ColorType::Grayscale, &[0]),
        2 => (png::ColorType::GrayscaleAlpha, &[0, 3]),
        3 => (png::ColorType::Rgb, &[0, 1, 2]),
        _ => (png::ColorType::Rgba, &[0, 1, 2, 3]),
    };
    let w = image.width as usize;
    let mut data = Vec::with_capacity(image.texels.len() * channels.len());
    for row in image.texels.chunks_exact(w.max(1)).rev() {
        for texel in row {
            data.extend(channels.iter().map(|&c| texel[c]));
        }
    }
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, image.width, image.height);
    encoder.set_color(color);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&data).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

/// A PixelTexture's SFImage as a PNG file with its component count; `None` for no image.
fn pixel_texture(pixels: &Image) -> Option<Encoded> {
    let decoded = image::pixel_texture(pixels)?;
    Some(Encoded {
        bytes: png_of(&decoded).ok()?,
        mime: "image/png",
        components: decoded.components,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The extension's formula (KHR_texture_transform README): `Offset × Rotation × Scale`,
    /// rotation `[cos r, sin r; -sin r, cos r]` (rows) applied to (u, v).
    fn apply(e: &Extension, [u, v]: [f32; 2]) -> [f32; 2] {
        let (s, c) = e.rotation.sin_cos();
        let (x, y) = (u * e.scale[0], v * e.scale[1]);
        [c * x + s * y + e.offset[0], -s * x + c * y + e.offset[1]]
    }

    fn vrml(t: &TextureTransform, st: [f32; 2]) -> [f32; 2] {
        t.matrix().transform_point2(Vec2::from(st)).to_array()
    }

    fn check(center: [f32; 2], rotation: f32, scale: [f32; 2], translation: [f32; 2]) -> Carried {
        let document = vrml_parser::parse("#VRML V2.0 utf8\nGroup {}").unwrap();
        let scene = vrml_runtime::resolve(&document, &Default::default())
            .unwrap()
            .scene;
        let t = TextureTransform {
            node: scene.roots()[0],
            center,
            rotation,
            scale,
            translation,
        };
        let carried = carry(&t);
        for st in [[0.0, 0.0], [1.0, 0.0], [0.3, 0.8], [-2.0, 5.0]] {
            let want = vrml(&t, st);
            let want = [want[0], 1.0 - want[1]];
            let got = match &carried {
                Carried::Extension(e) => apply(e, [st[0], 1.0 - st[1]]),
                Carried::Baked(m) => super::super::buffer::tex_coord(st, Some(m)),
                Carried::Identity => [st[0], 1.0 - st[1]],
            };
            assert!(
                (got[0] - want[0]).abs() < 1e-4 && (got[1] - want[1]).abs() < 1e-4,
                "{st:?}: {got:?} != {want:?} ({carried:?})"
            );
        }
        carried
    }

    #[test]
    fn the_extension_draws_what_vrml_draws() {
        // Translation alone: VRML moves the coordinates by +t, so v moves by -t.
        let c = check([0.0; 2], 0.0, [1.0; 2], [0.25, 0.5]);
        assert_eq!(
            c,
            Carried::Extension(Extension {
                offset: [0.25, -0.5],
                rotation: 0.0,
                scale: [1.0, 1.0]
            })
        );
        // Rotation about a centre, uniform scale: the extension, rotation reversed (v is down).
        let Carried::Extension(e) = check([0.5, 0.5], 0.3, [2.0, 2.0], [0.1, 0.0]) else {
            panic!("uniform scale is said by the extension")
        };
        assert!(
            (e.rotation - 0.3).abs() < 1e-6 || (e.rotation + 0.3).abs() < 1e-6,
            "{e:?}"
        );
        // Non-uniform scale without rotation: the extension.
        assert!(matches!(
            check([0.2, 0.0], 0.0, [2.0, 3.0], [0.0; 2]),
            Carried::Extension(_)
        ));
        // Non-uniform scale after a rotation: not the extension's order, so baked.
        assert!(matches!(
            check([0.5, 0.5], 0.7, [2.0, 0.5], [0.3, 0.1]),
            Carried::Baked(_)
        ));
        assert_eq!(check([0.0; 2], 0.0, [1.0; 2], [0.0; 2]), Carried::Identity);
    }

    #[test]
    fn pixel_texture_rows_are_flipped() {
        // 2 x 2 RGB, bottom row red green, top row blue white.
        let image = Image {
            width: 2,
            height: 2,
            components: 3,
            pixels: vec![0xFF0000, 0x00FF00, 0x0000FF, 0xFFFFFF],
        };
        let png = pixel_texture(&image).unwrap().bytes;
        let mut reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        reader.next_frame(&mut buf).unwrap();
        assert_eq!(
            &buf[..12],
            &[0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 0]
        );
    }

    #[test]
    fn files_are_sniffed() {
        assert!(
            encoded(b"hello".to_vec(), 100)
                .err()
                .unwrap()
                .contains("not a PNG")
        );
        assert!(
            encoded(b"GIF89a".to_vec(), 100)
                .err()
                .unwrap()
                .contains("bad GIF")
        );
        let mut gif = Vec::new();
        {
            let palette = [255, 0, 0, 0, 0, 255];
            let mut encoder = gif::Encoder::new(&mut gif, 2, 1, &palette).unwrap();
            let frame = gif::Frame {
                width: 2,
                height: 1,
                buffer: std::borrow::Cow::Borrowed(&[0, 1]),
                ..gif::Frame::default()
            };
            encoder.write_frame(&frame).unwrap();
        }
        let e = encoded(gif, 100).ok().unwrap();
        assert_eq!((e.mime, e.components), ("image/png", 3));
        assert!(e.bytes.starts_with(b"\x89PNG"));
        let big = png_of(&TextureImage {
            width: 20,
            height: 20,
            components: 3,
            texels: vec![[0; 4]; 400],
        })
        .unwrap();
        assert!(
            encoded(big, 100)
                .err()
                .unwrap()
                .contains("max_texture_pixels")
        );
    }
}
