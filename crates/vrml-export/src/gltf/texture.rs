//! Textures, embedded in the buffer: ImageTexture files read through [`Options::loader`]
//! (PNG and JPEG bytes as they are, recognised by their first bytes; GIF decoded and written
//! as PNG; anything else, or a file that cannot be read, is a warning and the shape is
//! untextured, 6.22), PixelTexture written as PNG (its SFImage is bottom row first with the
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
use std::io::Cursor;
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
            TextureSource::Pixel(image) => pixel_texture(image).map(|bytes| Encoded {
                bytes,
                mime: "image/png",
                components: image.components as u8,
            }),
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

/// A file's bytes as an image glTF carries: PNG and JPEG as they are, GIF re-encoded as PNG.
fn encoded(bytes: Vec<u8>, max_pixels: u64) -> Result<Encoded, String> {
    let check = |w: u64, h: u64| {
        if w == 0 || h == 0 {
            Err("the image is empty".to_string())
        } else if w * h > max_pixels {
            Err(format!(
                "the image has {w} x {h} pixels, more than the limit of {max_pixels} (Options::max_texture_pixels)"
            ))
        } else {
            Ok(())
        }
    };
    if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        // IHDR comes first: width, height, bit depth, colour type.
        if bytes.len() < 26 || &bytes[12..16] != b"IHDR" {
            return Err("bad PNG: no IHDR chunk first".into());
        }
        let be =
            |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
        check(be(16) as u64, be(20) as u64)?;
        // 4.6.11.2: a tRNS chunk (before the image data) counts as alpha.
        let alpha = png_has_trns(&bytes);
        let components = match bytes[25] {
            0 => 1 + alpha as u8,
            4 => 2,
            6 => 4,
            _ => 3 + alpha as u8, // RGB, palette
        };
        Ok(Encoded {
            bytes,
            mime: "image/png",
            components,
        })
    } else if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
        let (components, width, height) = jpeg_frame(&bytes).ok_or("bad JPEG: no frame header")?;
        check(width as u64, height as u64)?;
        Ok(Encoded {
            components,
            bytes,
            mime: "image/jpeg",
        })
    } else if bytes.starts_with(b"GIF8") {
        gif_as_png(&bytes, check)
    } else {
        Err("not a PNG, JPEG or GIF image".into())
    }
}

/// Whether a PNG has a tRNS chunk before its image data.
fn png_has_trns(bytes: &[u8]) -> bool {
    let mut i = 8;
    while i + 8 <= bytes.len() {
        let len = u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]) as usize;
        match &bytes[i + 4..i + 8] {
            b"tRNS" => return true,
            b"IDAT" | b"IEND" => return false,
            _ => i = i.saturating_add(12).saturating_add(len),
        }
    }
    false
}

/// A JPEG's frame header: components (1 for greyscale, else 3), width and height.
fn jpeg_frame(bytes: &[u8]) -> Option<(u8, u16, u16)> {
    let mut i = 2;
    while i + 9 < bytes.len() {
        if bytes[i] != 0xFF {
            return None;
        }
        let marker = bytes[i + 1];
        let len = u16::from_be_bytes([bytes[i + 2], bytes[i + 3]]) as usize;
        // SOF0..SOF15, except DHT (C4), JPG (C8) and DAC (CC): length, precision, height,
        // width, components.
        if (0xC0..=0xCF).contains(&marker) && !matches!(marker, 0xC4 | 0xC8 | 0xCC) {
            let height = u16::from_be_bytes([bytes[i + 5], bytes[i + 6]]);
            let width = u16::from_be_bytes([bytes[i + 7], bytes[i + 8]]);
            return Some((if bytes[i + 9] == 1 { 1 } else { 3 }, width, height));
        }
        i += 2 + len;
    }
    None
}

fn gif_as_png(
    bytes: &[u8],
    check: impl Fn(u64, u64) -> Result<(), String>,
) -> Result<Encoded, String> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let bad = |e: gif::DecodingError| format!("bad GIF: {e}");
    let mut decoder = options.read_info(Cursor::new(bytes)).map_err(bad)?;
    let (width, height) = (decoder.width() as usize, decoder.height() as usize);
    check(width as u64, height as u64)?;
    let frame = decoder
        .read_next_frame()
        .map_err(bad)?
        .ok_or("bad GIF: no image in it")?;
    // The first frame may cover part of the screen; the rest is transparent.
    let mut rgba = vec![0u8; width * height * 4];
    let (fw, fh) = (frame.width as usize, frame.height as usize);
    for (i, p) in frame.buffer.chunks_exact(4).enumerate().take(fw * fh) {
        let (x, y) = (frame.left as usize + i % fw, frame.top as usize + i / fw);
        if x < width && y < height {
            let at = (y * width + x) * 4;
            rgba[at..at + 4].copy_from_slice(p);
        }
    }
    let alpha = rgba.chunks_exact(4).any(|p| p[3] < 255);
    let grey = rgba.chunks_exact(4).all(|p| p[0] == p[1] && p[1] == p[2]);
    let components = match (grey, alpha) {
        (true, false) => 1,
        (true, true) => 2,
        (false, false) => 3,
        (false, true) => 4,
    };
    Ok(Encoded {
        bytes: png_rgba(width as u32, height as u32, &rgba)?,
        mime: "image/png",
        components,
    })
}

fn png_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    encode_png(width, height, png::ColorType::Rgba, rgba)
}

fn encode_png(
    width: u32,
    height: u32,
    color: png::ColorType,
    data: &[u8],
) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(color);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(data).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

/// A PixelTexture's SFImage as a PNG file: rows reversed (SFImage is bottom row first, 5.5),
/// each pixel's components taken from the high byte down. `None` for the empty image.
pub(super) fn pixel_texture(image: &Image) -> Option<Vec<u8>> {
    let c = image.components as usize;
    let (w, h) = (image.width as usize, image.height as usize);
    if w == 0 || h == 0 || !(1..=4).contains(&c) {
        return None;
    }
    let color = match c {
        1 => png::ColorType::Grayscale,
        2 => png::ColorType::GrayscaleAlpha,
        3 => png::ColorType::Rgb,
        _ => png::ColorType::Rgba,
    };
    let mut data = Vec::with_capacity(w * h * c);
    for row in (0..h).rev() {
        for x in 0..w {
            // The resolver checks the pixel count; a short list gives black, never a panic.
            let p = image.pixels.get(row * w + x).copied().unwrap_or(0);
            for k in 0..c {
                data.push((p >> (8 * (c - 1 - k))) as u8);
            }
        }
    }
    encode_png(image.width, image.height, color, &data).ok()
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
        let png = pixel_texture(&image).unwrap();
        let mut reader = png::Decoder::new(Cursor::new(png)).read_info().unwrap();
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
        let big = encode_png(20, 20, png::ColorType::Rgb, &[0; 1200]).unwrap();
        assert!(
            encoded(big, 100)
                .err()
                .unwrap()
                .contains("max_texture_pixels")
        );
    }
}
