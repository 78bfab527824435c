//! Shared by the glTF tests: convert a VRML text in-process and read the `.glb` back.

#![allow(dead_code)]

use serde_json::Value;
use vrml_export::gltf::{self, Container};

/// A `.glb` read back: its JSON, its BIN chunk, the writer's warnings.
pub struct Glb {
    pub json: Value,
    pub bin: Vec<u8>,
    pub warnings: Vec<String>,
    pub bytes: Vec<u8>,
}

/// Parse, resolve, read Inlines, tessellate and write `text` (at `location`, with `loader`).
pub fn convert_at(
    text: &str,
    location: &str,
    loader: Option<&dyn vrml_runtime::Loader>,
    container: Container,
) -> Result<(Vec<u8>, Vec<String>), String> {
    let document = vrml_parser::parse(text).map_err(|e| format!("parse: {e}"))?;
    let options = vrml_runtime::Options {
        loader,
        location,
        ..Default::default()
    };
    let mut resolved =
        vrml_runtime::resolve(&document, &options).map_err(|e| format!("resolve: {e:?}"))?;
    vrml_runtime::inline(&mut resolved, &options);
    let tessellation =
        vrml_geometry::tessellate(&resolved.scene, &vrml_geometry::Options::default())
            .map_err(|e| format!("tessellate: {e}"))?;
    let mut out = Vec::new();
    let export = vrml_export::Options {
        loader,
        location,
        ..Default::default()
    };
    let report = gltf::write(&resolved.scene, &tessellation, &export, container, &mut out)
        .map_err(|e| format!("write: {e}"))?;
    Ok((
        out,
        report.warnings.into_iter().map(|w| w.message).collect(),
    ))
}

pub fn convert(text: &str) -> Glb {
    let (bytes, warnings) = convert_at(text, "", None, Container::Binary).unwrap();
    read_glb(bytes, warnings)
}

pub fn read_glb(bytes: Vec<u8>, warnings: Vec<String>) -> Glb {
    let u32le = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().unwrap()) as usize;
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(u32le(4), 2);
    assert_eq!(u32le(8), bytes.len(), "the header's length");
    let json_len = u32le(12);
    assert_eq!(&bytes[16..20], b"JSON");
    assert_eq!(json_len % 4, 0);
    let json: Value = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    let at = 20 + json_len;
    let bin = if at < bytes.len() {
        let len = u32le(at);
        assert_eq!(&bytes[at + 4..at + 8], b"BIN\0");
        assert_eq!(len % 4, 0);
        assert_eq!(at + 8 + len, bytes.len());
        bytes[at + 8..].to_vec()
    } else {
        Vec::new()
    };
    // And the JSON is a glTF document gltf-json reads.
    let _: gltf_json::Root = serde_json::from_value(json.clone()).unwrap();
    Glb {
        json,
        bin,
        warnings,
        bytes,
    }
}

impl Glb {
    pub fn count(&self, key: &str) -> usize {
        self.json[key].as_array().map_or(0, |a| a.len())
    }

    /// Node `i`.
    pub fn node(&self, i: u64) -> &Value {
        &self.json["nodes"][i as usize]
    }

    /// The children of node `i`.
    pub fn children(&self, i: u64) -> Vec<u64> {
        self.node(i)["children"]
            .as_array()
            .map(|c| c.iter().map(|v| v.as_u64().unwrap()).collect())
            .unwrap_or_default()
    }

    pub fn roots(&self) -> Vec<u64> {
        self.json["scenes"][0]["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect()
    }

    /// The bytes of buffer view `v`.
    pub fn view(&self, v: u64) -> &[u8] {
        let view = &self.json["bufferViews"][v as usize];
        let offset = view["byteOffset"].as_u64().unwrap_or(0) as usize;
        let len = view["byteLength"].as_u64().unwrap() as usize;
        &self.bin[offset..offset + len]
    }

    /// The float values of accessor `a`.
    pub fn floats(&self, a: u64) -> Vec<f32> {
        let accessor = &self.json["accessors"][a as usize];
        assert_eq!(accessor["componentType"], 5126);
        self.view(accessor["bufferView"].as_u64().unwrap())
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
            .collect()
    }

    /// The first primitive of mesh `m`.
    pub fn primitive(&self, m: u64) -> &Value {
        &self.json["meshes"][m as usize]["primitives"][0]
    }

    pub fn material(&self, m: u64) -> &Value {
        &self.json["materials"][self.primitive(m)["material"].as_u64().unwrap() as usize]
    }

    /// The nodes with a mesh.
    pub fn shape_nodes(&self) -> Vec<&Value> {
        self.json["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|n| n.get("mesh").is_some())
            .collect()
    }
}
