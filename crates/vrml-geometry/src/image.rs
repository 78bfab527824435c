//! Texture images as VRML97 reads them: a PNG, JPEG or GIF file's bytes, or a PixelTexture's
//! SFImage, into RGBA texels with the component count that 4.6.11.2 gives the image. The
//! count decides how a texture meets the Material and the Color node (Tables 4.5 and 4.6), so
//! every consumer (the renderer, the glTF writer) takes it from here and draws alike. The
//! decoding itself is the `png`, `zune-jpeg` and `gif` crates' job.
//!
//! The component count of a file (4.6.11.2; GIF "follows the PNG rules"):
//! * PNG: grey 1, grey with alpha or a tRNS chunk 2, RGB 3, RGB with alpha or tRNS 4; a
//!   palette counts as grey when every entry has R = G = B.
//! * JPEG: greyscale 1, every other kind (YCbCr, CMYK...) 3.
//! * GIF: the first frame on its logical screen; grey when every colour shown has R = G = B;
//!   with alpha when it declares a transparent index or the frame leaves part of the screen
//!   uncovered (that part is transparent). The declared rule, like PNG's tRNS: a GIF with a
//!   transparent index that no pixel uses still has alpha.
//!
//! [`header`] gives the count and the size without decoding the pixels (a GIF's first frame
//! is decoded: its colours decide grey), for writers that carry the file as it is.

use std::io::Cursor;
use vrml_runtime::Image;
use zune_jpeg::zune_core::bytestream::ZCursor;
use zune_jpeg::zune_core::colorspace::ColorSpace;
use zune_jpeg::zune_core::options::DecoderOptions;

/// A decoded texture image.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TextureImage {
    /// Texels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// 1 intensity, 2 intensity and alpha, 3 RGB, 4 RGBA (4.6.11.2). Intensity images are
    /// stored with R = G = B.
    pub components: u8,
    /// `width * height` RGBA texels, left to right, bottom row first (texture space has its
    /// origin at the lower left, 4.6.11.1).
    pub texels: Vec<[u8; 4]>,
}

/// The file formats VRML97 names for ImageTexture (JPEG and PNG required, GIF recommended).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// PNG.
    Png,
    /// JPEG (JFIF).
    Jpeg,
    /// GIF (87a or 89a).
    Gif,
}

impl Format {
    /// The format of a file, recognised by its first bytes (not its name).
    pub fn of(bytes: &[u8]) -> Option<Format> {
        if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
            Some(Format::Png)
        } else if bytes.starts_with(&[0xFF, 0xD8]) {
            Some(Format::Jpeg)
        } else if bytes.starts_with(b"GIF8") {
            Some(Format::Gif)
        } else {
            None
        }
    }

    /// The MIME type.
    pub fn mime(self) -> &'static str {
        match self {
            Format::Png => "image/png",
            Format::Jpeg => "image/jpeg",
            Format::Gif => "image/gif",
        }
    }
}

/// A file's format, size and component count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Header {
    /// Its format.
    pub format: Format,
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// As [`TextureImage::components`].
    pub components: u8,
}

const NOT_AN_IMAGE: &str = "not a PNG, JPEG or GIF image";

/// Decode a PNG, JPEG or GIF file of at most `max_pixels` pixels. The error is one line
/// saying why.
pub fn decode(bytes: &[u8], max_pixels: u64) -> Result<TextureImage, String> {
    match Format::of(bytes) {
        Some(Format::Png) => png(bytes, max_pixels),
        Some(Format::Jpeg) => jpeg(bytes, max_pixels),
        Some(Format::Gif) => gif(bytes, max_pixels),
        None => Err(NOT_AN_IMAGE.into()),
    }
}

/// The format, size and component count of a PNG, JPEG or GIF file of at most `max_pixels`
/// pixels, reading only its headers (and a GIF's first frame).
pub fn header(bytes: &[u8], max_pixels: u64) -> Result<Header, String> {
    let format = Format::of(bytes).ok_or(NOT_AN_IMAGE)?;
    let (width, height, components) = match format {
        Format::Png => {
            let reader = png_reader(bytes, max_pixels)?;
            let info = reader.info();
            (info.width, info.height, png_components(info))
        }
        Format::Jpeg => {
            let (decoder, _) = jpeg_headers(bytes, max_pixels)?;
            let info = decoder.info().ok_or("bad JPEG: no header")?;
            (
                info.width as u32,
                info.height as u32,
                jpeg_components(&decoder),
            )
        }
        Format::Gif => {
            let image = gif(bytes, max_pixels)?;
            (image.width, image.height, image.components)
        }
    };
    Ok(Header {
        format,
        width,
        height,
        components,
    })
}

/// A PixelTexture's SFImage (5.5): bottom row first, each pixel one integer with its
/// components from the high byte down. `None` for no image (`0 0 0`, 6.33).
pub fn pixel_texture(image: &Image) -> Option<TextureImage> {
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
    Some(TextureImage {
        width: image.width,
        height: image.height,
        components: components as u8,
        texels,
    })
}

fn check_size(width: u32, height: u32, max_pixels: u64) -> Result<(), String> {
    let pixels = width as u64 * height as u64;
    if width == 0 || height == 0 {
        Err("the image is empty".into())
    } else if pixels > max_pixels {
        Err(format!(
            "the image has {width} x {height} pixels, more than the limit of {max_pixels} (Options::max_texture_pixels)"
        ))
    } else {
        Ok(())
    }
}

/// A PNG read up to its image data, its size checked first.
fn png_reader(bytes: &[u8], max_pixels: u64) -> Result<png::Reader<Cursor<&[u8]>>, String> {
    let mut decoder = png::Decoder::new_with_limits(
        Cursor::new(bytes),
        png::Limits {
            bytes: usize::try_from(max_pixels.saturating_mul(8)).unwrap_or(usize::MAX),
        },
    );
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let header = decoder
        .read_header_info()
        .map_err(|e| format!("bad PNG: {e}"))?;
    check_size(header.width, header.height, max_pixels)?;
    decoder.read_info().map_err(|e| format!("bad PNG: {e}"))
}

fn png_components(info: &png::Info) -> u8 {
    use png::ColorType;
    let alpha = info.trns.is_some() as u8;
    match info.color_type {
        ColorType::Grayscale => 1 + alpha,
        ColorType::GrayscaleAlpha => 2,
        ColorType::Rgb => 3 + alpha,
        ColorType::Rgba => 4,
        ColorType::Indexed => {
            let palette = info.palette.as_deref().unwrap_or(&[]);
            let grey = palette
                .chunks_exact(3)
                .all(|c| c[0] == c[1] && c[1] == c[2]);
            if grey { 1 + alpha } else { 3 + alpha }
        }
    }
}

fn png(bytes: &[u8], max_pixels: u64) -> Result<TextureImage, String> {
    use png::ColorType;
    let mut reader = png_reader(bytes, max_pixels)?;
    let components = png_components(reader.info());
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| "the PNG is too large".to_string())?;
    let mut buffer = vec![0; size];
    let frame = reader
        .next_frame(&mut buffer)
        .map_err(|e| format!("bad PNG: {e}"))?;
    let (width, height) = (frame.width, frame.height);
    let channels = match frame.color_type {
        ColorType::Grayscale => 1,
        ColorType::GrayscaleAlpha => 2,
        ColorType::Rgb => 3,
        ColorType::Rgba => 4,
        ColorType::Indexed => return Err("the PNG palette was not expanded".into()),
    };
    let texel = |p: &[u8]| match channels {
        1 => [p[0], p[0], p[0], 255],
        2 => [p[0], p[0], p[0], p[1]],
        3 => [p[0], p[1], p[2], 255],
        _ => [p[0], p[1], p[2], p[3]],
    };
    let texels = rows_bottom_up(&buffer, frame.line_size, width, height, channels, texel);
    Ok(TextureImage {
        width,
        height,
        components,
        texels,
    })
}

type Jpeg<'a> = zune_jpeg::JpegDecoder<ZCursor<&'a [u8]>>;

/// A JPEG decoder that has read the headers, its size checked, and its options.
fn jpeg_headers(bytes: &[u8], max_pixels: u64) -> Result<(Jpeg<'_>, DecoderOptions), String> {
    let options = DecoderOptions::default()
        .set_max_width(usize::try_from(max_pixels).unwrap_or(usize::MAX))
        .set_max_height(usize::try_from(max_pixels).unwrap_or(usize::MAX));
    let mut decoder = zune_jpeg::JpegDecoder::new_with_options(ZCursor::new(bytes), options);
    decoder
        .decode_headers()
        .map_err(|e| format!("bad JPEG: {e:?}"))?;
    let info = decoder.info().ok_or("bad JPEG: no header")?;
    check_size(info.width as u32, info.height as u32, max_pixels)?;
    Ok((decoder, options))
}

fn jpeg_components(decoder: &Jpeg) -> u8 {
    if decoder.input_colorspace() == Some(ColorSpace::Luma) {
        1
    } else {
        3
    }
}

fn jpeg(bytes: &[u8], max_pixels: u64) -> Result<TextureImage, String> {
    let (mut decoder, options) = jpeg_headers(bytes, max_pixels)?;
    let info = decoder.info().ok_or("bad JPEG: no header")?;
    let (width, height) = (info.width as u32, info.height as u32);
    let components = jpeg_components(&decoder);
    let out = if components == 1 {
        ColorSpace::Luma
    } else {
        ColorSpace::RGB
    };
    decoder.set_options(options.jpeg_set_out_colorspace(out));
    let pixels = decoder.decode().map_err(|e| format!("bad JPEG: {e:?}"))?;
    let channels = out.num_components();
    let texel = |p: &[u8]| match channels {
        1 => [p[0], p[0], p[0], 255],
        _ => [p[0], p[1], p[2], 255],
    };
    let line = width as usize * channels;
    let texels = rows_bottom_up(&pixels, line, width, height, channels, texel);
    Ok(TextureImage {
        width,
        height,
        components,
        texels,
    })
}

fn gif(bytes: &[u8], max_pixels: u64) -> Result<TextureImage, String> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let bad = |e: gif::DecodingError| format!("bad GIF: {e}");
    let mut decoder = options.read_info(Cursor::new(bytes)).map_err(bad)?;
    let (width, height) = (decoder.width() as u32, decoder.height() as u32);
    check_size(width, height, max_pixels)?;
    let frame = decoder
        .read_next_frame()
        .map_err(bad)?
        .ok_or("bad GIF: no image in it")?;
    // The frame may cover part of the screen; the rest is transparent.
    let mut screen = vec![[0u8; 4]; width as usize * height as usize];
    let (fw, fh) = (frame.width as usize, frame.height as usize);
    for (i, p) in frame.buffer.chunks_exact(4).enumerate().take(fw * fh) {
        let (x, y) = (frame.left as usize + i % fw, frame.top as usize + i / fw);
        if x < width as usize && y < height as usize {
            screen[y * width as usize + x] = [p[0], p[1], p[2], p[3]];
        }
    }
    let covered =
        frame.left == 0 && frame.top == 0 && fw >= width as usize && fh >= height as usize;
    let alpha = frame.transparent.is_some() || !covered;
    let grey = screen.iter().all(|p| p[0] == p[1] && p[1] == p[2]);
    let components = match (grey, alpha) {
        (true, false) => 1,
        (true, true) => 2,
        (false, false) => 3,
        (false, true) => 4,
    };
    let flat: Vec<u8> = screen.iter().flatten().copied().collect();
    let texels = rows_bottom_up(&flat, width as usize * 4, width, height, 4, |p| {
        [p[0], p[1], p[2], p[3]]
    });
    Ok(TextureImage {
        width,
        height,
        components,
        texels,
    })
}

/// Image rows are stored top first; texture space has its origin at the bottom (4.6.11.1).
fn rows_bottom_up(
    data: &[u8],
    line: usize,
    width: u32,
    height: u32,
    channels: usize,
    texel: impl Fn(&[u8]) -> [u8; 4],
) -> Vec<[u8; 4]> {
    let mut texels = Vec::with_capacity(width as usize * height as usize);
    for row in (0..height as usize).rev() {
        let start = row * line;
        let row = data
            .get(start..start + width as usize * channels)
            .unwrap_or(&[]);
        texels.extend(row.chunks_exact(channels).map(&texel));
    }
    // A short buffer (which the decoders do not produce) leaves black texels, never a panic.
    texels.resize(width as usize * height as usize, [0, 0, 0, 255]);
    texels
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A PNG written by the `png` crate's encoder.
    fn encode(
        width: u32,
        height: u32,
        color: png::ColorType,
        data: &[u8],
        palette: Option<&[u8]>,
    ) -> Vec<u8> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, width, height);
        encoder.set_color(color);
        encoder.set_depth(png::BitDepth::Eight);
        if let Some(p) = palette {
            encoder.set_palette(p.to_vec());
        }
        let mut writer = encoder.write_header().unwrap();
        writer.write_image_data(data).unwrap();
        writer.finish().unwrap();
        out
    }

    fn gif_file(width: u16, height: u16, palette: &[u8], frame: gif::Frame) -> Vec<u8> {
        let mut out = Vec::new();
        {
            let mut encoder = gif::Encoder::new(&mut out, width, height, palette).unwrap();
            encoder.write_frame(&frame).unwrap();
        }
        out
    }

    /// The header's count is the decoder's, for every file of the tests.
    fn both(bytes: &[u8]) -> TextureImage {
        let image = decode(bytes, 100).unwrap();
        let h = header(bytes, 100).unwrap();
        assert_eq!(
            (h.width, h.height, h.components),
            (image.width, image.height, image.components)
        );
        image
    }

    #[test]
    fn png_component_counts_and_row_order() {
        use png::ColorType;
        // Two rows: the top one red, the bottom one blue.
        let rgb = encode(1, 2, ColorType::Rgb, &[255, 0, 0, 0, 0, 255], None);
        let t = both(&rgb);
        assert_eq!(t.components, 3);
        assert_eq!(t.texels, vec![[0, 0, 255, 255], [255, 0, 0, 255]]);
        let grey = encode(2, 1, ColorType::Grayscale, &[10, 20], None);
        let t = both(&grey);
        assert_eq!((t.components, t.texels[1]), (1, [20, 20, 20, 255]));
        let grey_alpha = encode(1, 1, ColorType::GrayscaleAlpha, &[10, 128], None);
        assert_eq!(both(&grey_alpha).components, 2);
        let rgba = encode(1, 1, ColorType::Rgba, &[1, 2, 3, 4], None);
        let t = both(&rgba);
        assert_eq!((t.components, t.texels[0]), (4, [1, 2, 3, 4]));
        // A palette of greys is an intensity image; one colour in it makes it RGB.
        let greys = encode(
            2,
            1,
            ColorType::Indexed,
            &[0, 1],
            Some(&[9, 9, 9, 200, 200, 200]),
        );
        let t = both(&greys);
        assert_eq!((t.components, t.texels[1]), (1, [200, 200, 200, 255]));
        let colours = encode(
            2,
            1,
            ColorType::Indexed,
            &[0, 1],
            Some(&[9, 9, 9, 200, 0, 0]),
        );
        assert_eq!(both(&colours).components, 3);
        assert_eq!(header(&colours, 100).unwrap().format, Format::Png);
    }

    #[test]
    fn gif_alpha_is_what_the_file_declares() {
        let palette = [255, 0, 0, 0, 0, 255];
        let frame = |transparent, left, width| gif::Frame {
            left,
            width,
            height: 1,
            transparent,
            buffer: std::borrow::Cow::Owned(vec![0; width as usize]),
            ..gif::Frame::default()
        };
        // A transparent index, used by the second pixel.
        let mut used = frame(Some(1), 0, 2);
        used.buffer = std::borrow::Cow::Borrowed(&[0, 1]);
        let t = both(&gif_file(2, 1, &palette, used));
        assert_eq!(t.components, 4);
        assert_eq!(t.texels[0], [255, 0, 0, 255]);
        assert_eq!(t.texels[1][3], 0);
        // Declared but used by no pixel: still alpha, as a PNG's tRNS chunk is.
        assert_eq!(
            both(&gif_file(2, 1, &palette, frame(Some(1), 0, 2))).components,
            4
        );
        // No transparent index, the whole screen covered: opaque.
        assert_eq!(
            both(&gif_file(2, 1, &palette, frame(None, 0, 2))).components,
            3
        );
        // A frame that leaves a pixel of the screen uncovered: that pixel is transparent.
        let t = both(&gif_file(2, 1, &palette, frame(None, 1, 1)));
        assert_eq!(
            (t.components, t.texels[0][3], t.texels[1]),
            (4, 0, [255, 0, 0, 255])
        );
        // Grey colours only.
        let greys = [7, 7, 7, 90, 90, 90];
        assert_eq!(
            both(&gif_file(2, 1, &greys, frame(None, 0, 2))).components,
            1
        );
    }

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

    #[test]
    fn too_large_or_not_an_image_is_a_message() {
        let rgb = encode(4, 4, png::ColorType::Rgb, &[0; 48], None);
        let e = decode(&rgb, 15).unwrap_err();
        assert!(e.contains("max_texture_pixels"), "{e}");
        assert!(header(&rgb, 15).unwrap_err().contains("max_texture_pixels"));
        assert!(decode(b"hello", 100).unwrap_err().contains("not a PNG"));
        assert!(header(b"hello", 100).unwrap_err().contains("not a PNG"));
        assert!(decode(b"GIF89a", 100).unwrap_err().contains("bad GIF"));
        for bad in [&b"\x89PNG\r\n\x1a\nxx"[..], &[0xFF, 0xD8, 0xFF]] {
            let kind = if bad[0] == 0xFF {
                "bad JPEG"
            } else {
                "bad PNG"
            };
            assert!(decode(bad, 100).unwrap_err().contains(kind));
            assert!(header(bad, 100).unwrap_err().contains(kind));
        }
    }
}
