//! Wavefront OBJ with its MTL library.
//!
//! Each place of a Shape is one object and group (`o` and `g`, both named by the DEF names on
//! its path from the root, `Car/Wheel`, made unique with `#2`, `#3`...; `shape1`... when the
//! path has none), with its own vertices in world space: `v x y z` (followed by `r g b` when
//! the geometry has a Color node, the extension MeshLab, Blender and others read), `vt s t`
//! (with the TextureTransform applied: OBJ has none), `vn` (unit, through the inverse transpose
//! of the world matrix), then `usemtl` and its `f`, `l` (IndexedLineSet) or `p` (PointSet)
//! statements. Faces are counterclockwise seen from the front, as OBJ expects.
//!
//! The MTL has one material per Appearance (named by its DEF name, else its Material's, else
//! `appearance1`...), and `unlit` for Shapes without one:
//! `Ka` = ambientIntensity × diffuseColor, `Kd` = diffuseColor, `Ks` = specularColor,
//! `Ns` = 128 × shininess (4.14.4), `d` = 1 − transparency, `Ke` = emissiveColor, `illum 2`;
//! an unlit Shape (no Material, Table 4.5) is `Kd 1 1 1`, `illum 0`. An ImageTexture is
//! `map_Kd` with the path of the first of its URLs that the loader reads, relative to the
//! OBJ's folder (`-clamp on` when it does not repeat). A PixelTexture is not carried over: MTL
//! refers to image files, and the writer writes only the two files it is given; it gets a
//! warning, as does a MovieTexture (convert to `.glb` to keep pixel textures).

use crate::place::{Place, Places, path_name};
use crate::{Error, Options, Report};
use glam::Vec3;
use std::collections::HashSet;
use std::io::Write;
use std::path::{Component, Path, PathBuf};
use vrml_geometry::{Appearance, Tessellation, TextureSource};
use vrml_parser::Code;
use vrml_runtime::Scene;

/// Where the MTL library goes.
pub struct Mtl<'a> {
    /// Its file name as the OBJ names it (`mtllib {name}`): the MTL is written beside the OBJ.
    pub name: &'a str,
    /// The folder the OBJ is written to (an absolute path): texture paths in the MTL are made
    /// relative to it. Empty: texture paths are written as the loader found them.
    pub folder: &'a str,
    /// The MTL's bytes go here.
    pub out: &'a mut dyn Write,
}

/// Write the scene as OBJ to `obj` (world-space vertices, one group per Shape place) and its
/// materials to `mtl.out`, which `obj` names as `mtllib {mtl.name}`.
pub fn write_obj(
    scene: &Scene,
    tessellation: &Tessellation,
    options: &Options,
    obj: &mut dyn Write,
    mut mtl: Mtl<'_>,
) -> Result<Report, Error> {
    let mut report = Report::default();
    let names = material_names(scene, &tessellation.appearances);
    write_mtl(scene, tessellation, options, &names, &mut mtl, &mut report)?;

    let mut text = Text::default();
    text.push("# VRML97 in world space, written by wrl\nmtllib ");
    text.push(mtl.name);
    text.push("\n");
    let mut objects: HashSet<String> = HashSet::new();
    let (mut v_base, mut vt_base, mut vn_base) = (1u64, 1u64, 1u64);
    let mut places = Places::new(tessellation, true);
    while let Some(place) = places.next() {
        let instance = place.instance;
        report.non_finite(
            scene,
            &place,
            "they are written as 0 0 0, and the faces, segments and points using them are",
        );
        let name = object_name(scene, &place, &mut objects);
        text.push("o ");
        text.push(&name);
        text.push("\ng ");
        text.push(&name);
        text.push("\n");
        write_vertices(&place, tessellation, &mut text, obj)?;
        text.push("usemtl ");
        text.push(match instance.appearance {
            Some(a) => &names[a.index()],
            None => UNLIT,
        });
        text.push("\n");
        let mesh = place.mesh;
        let (vt, vn) = (!mesh.tex_coords.is_empty(), !place.normals.is_empty());
        for &t in mesh.triangles() {
            let Some(t) = place.triangle(t) else { continue };
            text.push("f");
            for v in t {
                text.push(" ");
                text.int(v_base + v as u64);
                if vt || vn {
                    text.push("/");
                }
                if vt {
                    text.int(vt_base + v as u64);
                }
                if vn {
                    text.push("/");
                    text.int(vn_base + v as u64);
                }
            }
            text.push("\n");
            text.flush_if_full(obj)?;
        }
        for &[a, b] in mesh.segments() {
            if place.good(a) && place.good(b) {
                text.push("l ");
                text.int(v_base + a as u64);
                text.push(" ");
                text.int(v_base + b as u64);
                text.push("\n");
                text.flush_if_full(obj)?;
            }
        }
        if mesh.point_count() > 0 {
            // One `p` statement per point keeps lines short.
            for v in 0..mesh.positions.len() as u32 {
                if place.good(v) {
                    text.push("p ");
                    text.int(v_base + v as u64);
                    text.push("\n");
                    text.flush_if_full(obj)?;
                }
            }
        }
        let n = mesh.positions.len() as u64;
        v_base += n;
        vt_base += if vt { n } else { 0 };
        vn_base += if vn { n } else { 0 };
    }
    text.flush(obj)?;
    Ok(report)
}

/// The name of the material of Shapes without an Appearance.
const UNLIT: &str = "unlit";

/// `v`, `vt` and `vn` of one place.
fn write_vertices(
    place: &Place,
    tessellation: &Tessellation,
    text: &mut Text,
    obj: &mut dyn Write,
) -> std::io::Result<()> {
    let mesh = place.mesh;
    for (v, p) in place.positions.iter().enumerate() {
        let p = if place.good(v as u32) { *p } else { [0.0; 3] };
        text.push("v");
        for x in p {
            text.push(" ");
            text.float(x);
        }
        if let Some(c) = mesh.colors.get(v) {
            for x in c {
                text.push(" ");
                text.float(*x);
            }
        }
        text.push("\n");
        text.flush_if_full(obj)?;
    }
    let transform = place
        .instance
        .appearance
        .and_then(|a| tessellation.appearances[a.index()].texture_transform)
        .map(|t| t.matrix());
    for &[s, t] in &mesh.tex_coords {
        let [s, t] = match transform {
            Some(m) => {
                let q = m * Vec3::new(s, t, 1.0);
                [q.x, q.y]
            }
            None => [s, t],
        };
        text.push("vt ");
        text.float(s);
        text.push(" ");
        text.float(t);
        text.push("\n");
        text.flush_if_full(obj)?;
    }
    for n in place.normals {
        text.push("vn");
        for x in n {
            text.push(" ");
            text.float(*x);
        }
        text.push("\n");
        text.flush_if_full(obj)?;
    }
    Ok(())
}

/// The object name of a place, unique in the file.
fn object_name(scene: &Scene, place: &Place, taken: &mut HashSet<String>) -> String {
    let base = path_name(scene, &place.instance.path)
        .map(|n| clean(&n))
        .unwrap_or_else(|| format!("shape{}", place.index + 1));
    let mut name = base.clone();
    let mut k = 1;
    while !taken.insert(name.clone()) {
        k += 1;
        name = format!("{base}#{k}");
    }
    name
}

/// A name safe on an OBJ or MTL line: no whitespace or control characters (VRML names have
/// none, but UTF-8 names from other tools might).
fn clean(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_whitespace() || c.is_control() {
                '_'
            } else {
                c
            }
        })
        .collect()
}

/// One unique material name per appearance.
fn material_names(scene: &Scene, appearances: &[Appearance]) -> Vec<String> {
    let mut taken: HashSet<String> = HashSet::from([UNLIT.to_string()]);
    appearances
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let def = scene
                .node(a.node)
                .def_name()
                .or_else(|| a.material.and_then(|m| scene.node(m.node).def_name()));
            let base = def.map_or_else(|| format!("appearance{}", i + 1), clean);
            let mut name = base.clone();
            let mut k = 1;
            while !taken.insert(name.clone()) {
                k += 1;
                name = format!("{base}#{k}");
            }
            name
        })
        .collect()
}

fn write_mtl(
    scene: &Scene,
    tessellation: &Tessellation,
    options: &Options,
    names: &[String],
    mtl: &mut Mtl,
    report: &mut Report,
) -> Result<(), Error> {
    let mut text = Text::default();
    text.push("# VRML97 materials, written by wrl\n");
    let used_unlit = tessellation
        .instances
        .iter()
        .any(|i| i.appearance.is_none());
    if used_unlit {
        text.push("\nnewmtl unlit\nKa 0 0 0\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 0\n");
    }
    // A place to point warnings at: the first place that uses the appearance.
    let mut path_of = vec![None; tessellation.appearances.len()];
    for instance in &tessellation.instances {
        if let Some(a) = instance.appearance {
            path_of[a.index()].get_or_insert(instance.path.as_slice());
        }
    }
    for (i, a) in tessellation.appearances.iter().enumerate() {
        let path = path_of[i].unwrap_or(&[]);
        text.push("\nnewmtl ");
        text.push(&names[i]);
        text.push("\n");
        let rgb = |text: &mut Text, key: &str, c: [f32; 3]| {
            text.push(key);
            for x in c {
                text.push(" ");
                text.float(x);
            }
            text.push("\n");
        };
        match a.material {
            Some(m) => {
                rgb(
                    &mut text,
                    "Ka",
                    m.diffuse_color.map(|c| c * m.ambient_intensity),
                );
                rgb(&mut text, "Kd", m.diffuse_color);
                rgb(&mut text, "Ks", m.specular_color);
                text.push("Ns ");
                text.float(128.0 * m.shininess);
                text.push("\nd ");
                text.float(1.0 - m.transparency);
                text.push("\n");
                rgb(&mut text, "Ke", m.emissive_color);
                text.push("illum 2\n");
            }
            None => text.push("Ka 0 0 0\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 0\n"),
        }
        let Some(texture) = &a.texture else { continue };
        match &texture.source {
            TextureSource::Image { url } => match texture_path(options, url, mtl.folder) {
                Some(path) => {
                    text.push("map_Kd ");
                    if !(texture.repeat_s && texture.repeat_t) {
                        text.push("-clamp on ");
                    }
                    text.push(&path);
                    text.push("\n");
                }
                None => report.warn(
                    scene,
                    texture.node,
                    path,
                    Code::Texture,
                    format!(
                        "url: none of {} could be read: the material has no map_Kd",
                        url.join(", ")
                    ),
                ),
            },
            TextureSource::Pixel(_) => report.warn(
                scene,
                texture.node,
                path,
                Code::Texture,
                "an MTL refers to image files, and a PixelTexture is none: the material keeps its colours without the texture (convert to .glb to keep it)",
            ),
            TextureSource::Movie { .. } => report.warn(
                scene,
                texture.node,
                path,
                Code::Texture,
                "a MovieTexture is not carried over to MTL: the material has no map_Kd",
            ),
        }
    }
    mtl.out.write_all(text.bytes.as_slice())?;
    Ok(())
}

/// The path of the first URL of `urls` the loader reads (4.5.2), relative to `folder` when
/// both are absolute; without a loader, the first URL as written (relative to the scene file,
/// so right when the OBJ is written beside it).
fn texture_path(options: &Options, urls: &[String], folder: &str) -> Option<String> {
    let Some(loader) = options.loader else {
        return urls.first().cloned();
    };
    let found = urls
        .iter()
        .find_map(|url| loader.load(options.location, url).ok())?;
    Some(relative(Path::new(&found.location), Path::new(folder)))
}

/// `path` relative to `folder`, with `/` separators (both absolute; otherwise `path` as it is).
fn relative(path: &Path, folder: &Path) -> String {
    if !path.is_absolute() || !folder.is_absolute() {
        return path.to_string_lossy().into_owned();
    }
    let p: Vec<Component> = path.components().collect();
    let f: Vec<Component> = folder.components().collect();
    let common = p.iter().zip(&f).take_while(|(a, b)| a == b).count();
    let mut out = PathBuf::new();
    for _ in common..f.len() {
        out.push("..");
    }
    for c in &p[common..] {
        out.push(c.as_os_str());
    }
    let parts: Vec<String> = out
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    parts.join("/")
}

/// Text gathered before each write, with fast number formatting.
#[derive(Default)]
struct Text {
    bytes: Vec<u8>,
    floats: ryu::Buffer,
    ints: itoa::Buffer,
}

impl Text {
    const SIZE: usize = 64 << 10;

    fn push(&mut self, s: &str) {
        self.bytes.extend_from_slice(s.as_bytes());
    }

    /// The shortest text that reads back as `x`, without a needless `.0` (`1`, `0.5`, `1e-7`).
    fn float(&mut self, x: f32) {
        if !x.is_finite() {
            self.bytes.push(b'0');
            return;
        }
        let s = self.floats.format_finite(x);
        let s = s.strip_suffix(".0").unwrap_or(s);
        self.bytes.extend_from_slice(s.as_bytes());
    }

    fn int(&mut self, n: u64) {
        let s = self.ints.format(n);
        self.bytes.extend_from_slice(s.as_bytes());
    }

    fn flush_if_full(&mut self, out: &mut dyn Write) -> std::io::Result<()> {
        if self.bytes.len() >= Self::SIZE {
            self.flush(out)?;
        }
        Ok(())
    }

    fn flush(&mut self, out: &mut dyn Write) -> std::io::Result<()> {
        out.write_all(&self.bytes)?;
        self.bytes.clear();
        Ok(())
    }
}
