//! The two containers: `.glb` (a 12-byte header, the JSON chunk padded with spaces, the BIN
//! chunk padded with zeros, glTF 2.0 4.4) and `.gltf` (the JSON with the buffer as a base64
//! `data:` URI, so the output is one self-contained file). Both stream the buffer after the
//! JSON, from the meshes' own arrays.

use super::buffer::{Layout, align4};
use crate::Error;
use base64::engine::general_purpose::STANDARD;
use base64::write::EncoderWriter;
use gltf_json as json;
use std::io::Write;

/// The largest .glb: its header holds the total length in 32 bits.
const MAX_GLB: u64 = u32::MAX as u64;

fn json_error(e: json::Error) -> Error {
    Error::Io(std::io::Error::other(e))
}

/// Give the document its one buffer (when there is data) with `uri`.
fn set_buffer(root: &mut json::Root, layout: &Layout, uri: Option<String>) {
    root.buffers.clear();
    if layout.len > 0 {
        root.buffers.push(json::Buffer {
            byte_length: layout.len.into(),
            name: None,
            uri,
            extensions: None,
            extras: Default::default(),
        });
    }
}

pub(super) fn glb(
    root: &mut json::Root,
    layout: &Layout,
    out: &mut dyn Write,
) -> Result<(), Error> {
    set_buffer(root, layout, None);
    let mut text = json::serialize::to_vec(root).map_err(json_error)?;
    text.resize(align4(text.len() as u64) as usize, b' ');
    let bin = if layout.len > 0 { 8 + layout.len } else { 0 };
    let total = 12 + 8 + text.len() as u64 + bin;
    if total > MAX_GLB {
        return Err(Error::TooBig(format!(
            "the .glb would have {total} bytes; its header holds at most {MAX_GLB} (write .gltf? it has the same limit on its buffer)"
        )));
    }
    let u32le = |n: u64| (n as u32).to_le_bytes();
    out.write_all(b"glTF")?;
    out.write_all(&2u32.to_le_bytes())?;
    out.write_all(&u32le(total))?;
    out.write_all(&u32le(text.len() as u64))?;
    out.write_all(b"JSON")?;
    out.write_all(&text)?;
    drop(text);
    if layout.len > 0 {
        out.write_all(&u32le(layout.len))?;
        out.write_all(b"BIN\0")?;
        layout.write(out)?;
    }
    out.flush()?;
    Ok(())
}

pub(super) fn gltf(
    root: &mut json::Root,
    layout: &Layout,
    out: &mut dyn Write,
) -> Result<(), Error> {
    // The JSON is written around a marker that stands where the base64 text goes.
    const PREFIX: &str = "data:application/octet-stream;base64,";
    const MARKER: &str = "data:application/octet-stream;base64,\u{1}wrl-buffer\u{1}";
    set_buffer(root, layout, Some(MARKER.to_string()));
    let text = json::serialize::to_string_pretty(root).map_err(json_error)?;
    // serde_json escapes the control characters, so the marker cannot collide with a name.
    let marker = json::serialize::to_string(MARKER).map_err(json_error)?;
    let marker = &marker[1..marker.len() - 1];
    let (before, after) = match text.find(marker) {
        Some(at) => (&text[..at], &text[at + marker.len()..]),
        None => (text.as_str(), ""),
    };
    out.write_all(before.as_bytes())?;
    if layout.len > 0 {
        out.write_all(PREFIX.as_bytes())?;
        let mut encoder = EncoderWriter::new(&mut *out, &STANDARD);
        layout.write(&mut encoder)?;
        encoder.finish()?;
    }
    out.write_all(after.as_bytes())?;
    out.write_all(b"\n")?;
    out.flush()?;
    Ok(())
}
