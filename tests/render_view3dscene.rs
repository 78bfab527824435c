//! `wrl render` against Castle Game Engine's view3dscene (`../shared/peers/render.sh`), on the
//! valid corpus scenes that view3dscene renders not blank: same size, same viewpoint (the first
//! Viewpoint, or for a scene without one view3dscene's framing of the bounding box), and the
//! renderer's documented switches for the ways Castle draws what the spec leaves open or departs
//! from it ([`castle_options`]: RGB textures multiplied by the diffuse colour, a global ambient
//! of 0.2, a dark grey default background, white panorama faces for missing images, the near
//! plane at 0.6 avatarSize[0], Text drawn from its texture font) and its line and point sizes.
//!
//! For each scene: the silhouette (the pixels that differ from the background alone) must agree
//! with an intersection-over-union of at least 0.95, and the mean colour difference over the
//! pixels both cover must be at most 10/255; the issue asks for 90 % of the scenes
//! ([`MIN_AGREEING`]). Every scene view3dscene draws is counted, and one `wrl` cannot resolve
//! counts as failing. Scenes where view3dscene draws what VRML97 does not have ([`KNOWN`]: Castle
//! extensions, geometry outside a Shape) fail, and their lines say why. The test prints the
//! distribution and the ten worst scenes.
//!
//! Which pixels are background: a pixel is background when every channel is within
//! [`BACKGROUND`] of the picture of the background alone (our Background drawn from the same
//! camera, which is view3dscene's dark grey where the scene has none), covered when some channel
//! differs by more than [`COVERED`]. A pixel in between (a face in shadow on a dark sky, where a
//! difference of 1 would flip a single threshold) is neither, in that picture. The two
//! silhouettes disagree at a pixel that is covered in one picture and background in the other,
//! unless the other picture covers a pixel within [`EDGE`] of it: the same edge drawn a pixel
//! apart (the two rasterizers round edges, anti-alias and place one-pixel lines differently)
//! is not a different silhouette. IoU = agreeing covered pixels / (agreeing covered +
//! disagreeing); the strict IoU, without that tolerance, is printed beside it.
//!
//! `cargo test` compares a fixed sample (every 8th valid file, 55, of which view3dscene draws
//! 33, at 400 x 300);
//! `scripts/render-corpus.sh` compares every valid file at 800 x 600 (environment:
//! `WRL_RENDER_CORPUS=all`, `WRL_RENDER_SIZE=800x600`). view3dscene's pictures are cached in
//! the temporary directory, keyed by the file's bytes and the size.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use vrml_render::{Camera, Image, Options};
use vrml_runtime::FileLoader;

/// The share of the scenes view3dscene draws that must agree: the target. The whole
/// corpus reaches 0.940 (264 of 281; README, Rendering). It was 0.8 until a change of the
/// test's corpus path cost three scenes their Inlines and the test still passed.
const MIN_AGREEING: f64 = 0.9;

/// Scenes where view3dscene draws what VRML97 does not have and we keep the spec's picture,
/// each with its reason (the README's render section lists them). They are counted, and fail.
const KNOWN: &[(&str, &str)] = &[
    (
        "coin3d+coin/models/io/correct/bug199-ok.wrl",
        GEOMETRY_AS_CHILD,
    ),
    (
        "coin3d+coin/models/vrml97/sensors/touch_and_fan_in.wrl",
        GEOMETRY_AS_CHILD,
    ),
    (
        "castle-engine+demo-models/fog/fog_volumetric/exp_x.wrl",
        VOLUMETRIC_FOG,
    ),
    (
        "castle-engine+demo-models/fog/fog_volumetric/exp_z.wrl",
        VOLUMETRIC_FOG,
    ),
    (
        "castle-engine+demo-models/fog/fog_volumetric/linear_x.wrl",
        VOLUMETRIC_FOG,
    ),
    (
        "castle-engine+demo-models/fog/fog_volumetric/linear_z.wrl",
        VOLUMETRIC_FOG,
    ),
    (
        "castle-engine+demo-models/navigation/castle_extensions/viewpoint_up_down_fields.wrl",
        "the camera is given by Castle's Viewpoint extension fields `direction` and `up`; VRML97's Viewpoint has `orientation` only (6.53), so the spec's camera looks along -Z",
    ),
];

const GEOMETRY_AS_CHILD: &str = "geometry nodes (Text, Box, Sphere) stand directly in a group's children; only child nodes may (4.6.5, Table 4.3: the resolver warns), so nothing is drawn, where view3dscene draws them as if in a Shape";
const VOLUMETRIC_FOG: &str = "Castle's Fog extension `volumetric` (fog by height along volumetricDirection); VRML97's Fog (6.19) fogs by distance from the viewer, which is what is drawn";

/// A pixel is background when no channel differs from the background alone by more than this.
const BACKGROUND: i32 = 4;
/// A pixel is covered when some channel differs from the background alone by more than this.
const COVERED: i32 = 16;
/// How far apart (in pixels, along x and y) the same edge may be drawn in the two pictures:
/// a pixel covered in one picture only still agrees when the other covers a pixel this close.
const EDGE: isize = 1;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// One sample per pixel, as view3dscene's screenshots, and every switch as view3dscene draws
/// (`Options::like_view3dscene`; geometry.md D1, G6, G7).
fn castle_options<'a>(
    width: u32,
    height: u32,
    loader: &'a FileLoader,
    location: &'a str,
) -> Options<'a> {
    Options {
        width,
        height,
        samples: 1,
        loader: Some(loader),
        location,
        ..Options::default()
    }
    .like_view3dscene()
}

/// view3dscene's camera for a scene without a Viewpoint (CameraViewpointForWholeScene in
/// Castle Game Engine): looking along -Z from the box's centre, moved back to 2 average sizes
/// in front of the box.
fn castle_framing(bounds: Option<[glam::Vec3; 2]>) -> Camera {
    let mut camera = Camera::default();
    if let Some([min, max]) = bounds {
        let average = ((max[0] - min[0]) + (max[1] - min[1]) + (max[2] - min[2])) / 3.0;
        camera.position = glam::Vec3::new(
            (min[0] + max[0]) / 2.0,
            (min[1] + max[1]) / 2.0,
            max[2] + 2.0 * average,
        );
    }
    camera
}

/// The world box of everything drawn as Castle Game Engine computes it: each shape's box in its
/// own coordinates, its eight corners carried into the world (TBox3D.Transform), so that a
/// rotated shape counts with the box around its turned box, not around its points.
fn castle_bounds(
    scene: &vrml_runtime::Scene,
    tessellation: &vrml_geometry::Tessellation,
) -> Option<[glam::Vec3; 2]> {
    let mut out: Option<[glam::Vec3; 2]> = None;
    let mut add = |p: glam::Vec3| {
        if p.is_finite() {
            out = Some(match out {
                None => [p, p],
                Some([a, b]) => [a.min(p), b.max(p)],
            });
        }
    };
    for instance in &tessellation.instances {
        let mesh = &tessellation.meshes[instance.mesh.index()];
        if scene.node(mesh.node).type_name() == "Extrusion" {
            // Castle's Extrusion box holds its points in world space (tight).
            for &p in &mesh.positions {
                add(instance.world.transform_point3(glam::Vec3::from(p)));
            }
            continue;
        }
        let mut points = mesh.positions.iter().map(|&p| glam::Vec3::from(p));
        let Some(first) = points.next() else {
            continue;
        };
        let (mut min, mut max) = points.fold((first, first), |(a, b), p| (a.min(p), b.max(p)));
        let geometry = scene.node(mesh.node);
        if geometry.type_name() == "Text" {
            // Castle's box of a Text is its layout, not its ink (Text_LocalBoundingBox).
            [min, max] = castle_text_box(scene, geometry);
        }
        for corner in 0..8 {
            let pick = |bit: usize, lo: f32, hi: f32| if corner & bit == 0 { lo } else { hi };
            let local = glam::Vec3::new(
                pick(1, min.x, max.x),
                pick(2, min.y, max.y),
                pick(4, min.z, max.z),
            );
            add(instance.world.transform_point3(local));
        }
    }
    out
}

/// Castle's box of a Text node (Text_LocalBoundingBox), as view3dscene 4.2 frames it (measured:
/// a one-line and a three-line Text without a Viewpoint, in every minor justification, framed
/// alike around the glyphs). Castle draws a 20-pixel DejaVu bitmap scaled by `size` / 19 (19
/// pixels is the height of "Wy" in it, TCastleFont.RowHeight), each glyph advancing by its
/// advance rounded to whole pixels; along x the widest line so measured, placed by the major
/// justification; along y whole rows of `size × spacing`, by the minor justification, the
/// baselines a "descend" of 3 bitmap pixels × spacing above the row's bottom (FIRST: the first
/// baseline on y = 0).
fn castle_text_box(scene: &vrml_runtime::Scene, text: &vrml_runtime::Node) -> [glam::Vec3; 2] {
    /// Castle's bitmap font: pixels per em, RowHeight and Descend (same in all three families).
    const EM: f32 = 20.0;
    const ROW: f32 = 19.0;
    const DESCEND: f32 = 3.0;
    let strings = text
        .field("string")
        .and_then(|v| v.as_str_slice())
        .unwrap_or(&[]);
    let lines = strings.len().max(1) as f32;
    let style = text
        .field("fontStyle")
        .and_then(|v| v.as_node())
        .map(|id| scene.node(id));
    let font = style.map_or_else(vrml_geometry::text::FontStyle::default, |s| {
        vrml_geometry::text::FontStyle::from_node(s)
    });
    let (size, spacing) = (font.size, font.spacing);
    let scale = size / ROW;
    let width = strings
        .iter()
        .map(|s| {
            vrml_geometry::text::advances(&font, s)
                .iter()
                .map(|a| (a * EM).round())
                .sum::<f32>()
                * scale
        })
        .fold(0.0, f32::max);
    let major = font.justify.first().map_or("BEGIN", String::as_str);
    let minor = font.justify.get(1).map_or("FIRST", String::as_str);
    let (x0, x1) = match major {
        "MIDDLE" => (-width / 2.0, width / 2.0),
        "END" => (-width, 0.0),
        _ => (0.0, width),
    };
    let line = size * spacing;
    let descend = DESCEND * scale * spacing;
    let (y0, y1) = match minor {
        "BEGIN" => (-lines * line, 0.0),
        "END" => (0.0, lines * line),
        "MIDDLE" => (-lines * line / 2.0, lines * line / 2.0),
        _ => (-(lines - 1.0) * line - descend, line - descend),
    };
    [glam::Vec3::new(x0, y0, 0.0), glam::Vec3::new(x1, y1, 0.0)]
}

/// FNV-1a over the bytes: the cache key of view3dscene's picture of a file.
fn fnv(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    })
}

/// What view3dscene made of a file.
enum Peer {
    Picture(Image),
    /// render.sh exit 3: view3dscene draws nothing visible.
    Blank,
    /// render.sh exit 1 (or anything else): it failed or could not load the file.
    Failed,
}

fn view3dscene(file: &Path, width: u32, height: u32, cache: &Path) -> Option<Peer> {
    let bytes = std::fs::read(file).expect("corpus file is readable");
    let key = format!("{:016x}-{width}x{height}", fnv(&bytes));
    let png = cache.join(format!("{key}.png"));
    let status = cache.join(format!("{key}.status"));
    if !status.is_file() {
        // For quick runs while view3dscene's pictures are being made elsewhere.
        if std::env::var_os("WRL_RENDER_CACHED_ONLY").is_some() {
            return None;
        }
        let out = Command::new(root().join("../shared/peers/render.sh"))
            .arg(file)
            .arg(&png)
            .arg(width.to_string())
            .arg(height.to_string())
            .env("RENDER_TIMEOUT", "120")
            .output()
            .expect("render.sh runs");
        let code = out.status.code().unwrap_or(-1);
        std::fs::write(&status, code.to_string()).expect("cache is writable");
    }
    let code = std::fs::read_to_string(&status).unwrap_or_default();
    Some(match code.trim() {
        "0" => match std::fs::read(&png)
            .ok()
            .and_then(|b| Image::read_png(&b).ok())
        {
            Some(image) => Peer::Picture(image),
            None => Peer::Failed,
        },
        "3" => Peer::Blank,
        _ => Peer::Failed,
    })
}

/// Our picture of `file` and of its background alone (same camera), or why there is none.
fn ours(corpus: &Path, file: &Path, width: u32, height: u32) -> Result<Ours, String> {
    let bytes = std::fs::read(file).map_err(|e| e.to_string())?;
    let text = vrml_parser::decode(&bytes, &vrml_parser::Options::default())
        .map_err(|e| format!("decode: {e}"))?;
    let document = vrml_parser::parse(&text.text).map_err(|e| format!("parse: {e}"))?;
    // Textures and Inlines may sit in sibling folders of the corpus repository.
    let repository = file
        .strip_prefix(corpus)
        .ok()
        .and_then(|p| p.components().next())
        .map_or_else(|| file.parent().unwrap().to_path_buf(), |c| corpus.join(c));
    let loader = FileLoader::new(repository);
    let location = file.to_string_lossy().into_owned();
    let resolve_options = vrml_runtime::Options {
        loader: Some(&loader),
        location: &location,
        ..vrml_runtime::Options::default()
    };
    let mut resolved =
        vrml_runtime::resolve(&document, &resolve_options).map_err(|e| format!("resolve: {e}"))?;
    // The Inline worlds, as `wrl render` reads them (a file that cannot be read is left out).
    vrml_runtime::inline(&mut resolved, &resolve_options);
    let scene = resolved.scene;
    let mut options = castle_options(width, height, &loader, &location);
    options.sources = &resolved.sources;
    let tessellation =
        vrml_geometry::tessellate(&scene, &options.geometry).map_err(|e| e.to_string())?;
    let has_viewpoint = scene
        .walk()
        .any(|v| scene.node(v.node).type_name() == "Viewpoint");
    if !has_viewpoint {
        // view3dscene frames the box of the scene as its first events leave it (a heads-up
        // display moved to the viewer, a PROTO turned by a ProximitySensor), seen from the
        // default viewer.
        let set = vrml_render::first_events(&scene, &Camera::default(), options.max_places);
        let bounds = if set.is_empty() {
            castle_bounds(&scene, &tessellation)
        } else {
            let mut edited = scene.clone();
            for (node, field, value) in set {
                let _ = edited.set_field(node, &field, value);
            }
            let moved =
                vrml_geometry::tessellate(&edited, &options.geometry).map_err(|e| e.to_string())?;
            castle_bounds(&edited, &moved)
        };
        options.camera = Some(castle_framing(bounds));
    }
    let rendered = vrml_render::render_tessellation(&scene, &tessellation, &options)
        .map_err(|e| e.to_string())?;
    let background = vrml_render::render_background(&scene, rendered.camera, &options)
        .map_err(|e| e.to_string())?;
    // Some Text shape is drawn (from PROTOs, Inlines and gzipped files too).
    let has_text = tessellation.instances.iter().any(|i| {
        let mesh = &tessellation.meshes[i.mesh.index()];
        scene.node(mesh.node).type_name() == "Text" && !mesh.positions.is_empty()
    });
    Ok(Ours {
        image: rendered.image,
        background: background.image,
        has_text,
    })
}

/// What [`ours`] makes of a scene.
struct Ours {
    image: Image,
    background: Image,
    /// Whether some Text shape is drawn.
    has_text: bool,
}

/// The comparison of two pictures of one scene.
#[derive(Clone, Copy, Debug, Default)]
struct Score {
    iou: f64,
    /// Mean of |ΔR| + |ΔG| + |ΔB| over 3, over the pixels both silhouettes hold (0..255).
    color: f64,
}

impl Score {
    fn passes(&self) -> bool {
        self.iou >= 0.95 && self.color <= 10.0
    }
}

/// How far each pixel is from the background alone: the largest channel difference.
fn distance(image: &Image, background: &Image) -> Vec<i32> {
    image
        .rgb
        .chunks(3)
        .zip(background.rgb.chunks(3))
        .map(|(p, b)| {
            (0..3)
                .map(|k| (p[k] as i32 - b[k] as i32).abs())
                .max()
                .unwrap_or(0)
        })
        .collect()
}

/// Whether some pixel within `EDGE` pixels of `i` (a square around it) is covered.
fn covered_near(d: &[i32], width: usize, i: usize) -> bool {
    let height = d.len() / width;
    let (x, y) = ((i % width) as isize, (i / width) as isize);
    (-EDGE..=EDGE).any(|dy| {
        (-EDGE..=EDGE).any(|dx| {
            let (nx, ny) = (x + dx, y + dy);
            nx >= 0
                && ny >= 0
                && (nx as usize) < width
                && (ny as usize) < height
                && d[ny as usize * width + nx as usize] > COVERED
        })
    })
}

/// The scores of two pictures of one scene: strict, and with the edge tolerance.
fn compare(ours: &Image, peer: &Image, background: &Image) -> (Score, Score) {
    let a = distance(ours, background);
    let b = distance(peer, background);
    let width = ours.width as usize;
    let (mut agree, mut strict_clash, mut clash, mut sum) = (0u64, 0u64, 0u64, 0u64);
    for (i, (&x, &y)) in a.iter().zip(&b).enumerate() {
        let strict = (x > COVERED && y <= BACKGROUND) || (y > COVERED && x <= BACKGROUND);
        if strict {
            strict_clash += 1;
            // Covered in one picture only: a disagreement unless the other picture covers a
            // pixel next to it (the same edge, placed a pixel apart).
            let other = if x > COVERED { &b } else { &a };
            if !covered_near(other, width, i) {
                clash += 1;
            }
        } else if x > COVERED || y > COVERED {
            agree += 1;
            sum += (0..3)
                .map(|k| (ours.rgb[i * 3 + k] as i32 - peer.rgb[i * 3 + k] as i32).unsigned_abs())
                .sum::<u32>() as u64;
        }
    }
    let color = if agree == 0 {
        0.0
    } else {
        sum as f64 / agree as f64 / 3.0
    };
    let iou = |agreeing: u64, disagreeing: u64| {
        if agreeing + disagreeing == 0 {
            1.0
        } else {
            agreeing as f64 / (agreeing + disagreeing) as f64
        }
    };
    (
        Score {
            iou: iou(agree, strict_clash),
            color,
        },
        Score {
            iou: iou(agree + strict_clash - clash, clash),
            color,
        },
    )
}

/// Put ours and view3dscene's side by side, for looking at the worst cases.
fn side_by_side(ours: &Image, peer: &Image) -> Image {
    let (w, h) = (ours.width as usize, ours.height as usize);
    let mut rgb = vec![0u8; w * 2 * h * 3];
    for y in 0..h {
        rgb[y * w * 6..y * w * 6 + w * 3].copy_from_slice(&ours.rgb[y * w * 3..(y + 1) * w * 3]);
        rgb[y * w * 6 + w * 3..(y + 1) * w * 6]
            .copy_from_slice(&peer.rgb[y * w * 3..(y + 1) * w * 3]);
    }
    Image {
        width: ours.width * 2,
        height: ours.height,
        rgb,
    }
}

fn bucket_line(label: &str, values: &[f64], edges: &[f64]) -> String {
    let mut line = format!("{label}:");
    let mut lower = f64::NEG_INFINITY;
    for &edge in edges.iter().chain([f64::INFINITY].iter()) {
        let n = values.iter().filter(|&&v| v >= lower && v < edge).count();
        let name = match (lower.is_finite(), edge.is_finite()) {
            (false, _) => format!("<{edge}"),
            (_, false) => format!(">={lower}"),
            _ => format!("[{lower},{edge})"),
        };
        line.push_str(&format!(" {name}: {n}"));
        lower = edge;
    }
    line
}

#[test]
fn renders_agree_with_view3dscene() {
    let Some(corpus) = common::corpus() else {
        return;
    };
    let render_sh = root().join("../shared/peers/render.sh");
    let installed = Command::new("view3dscene")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !installed || !render_sh.is_file() {
        common::report(
            "SKIPPED: view3dscene (Debian package view3dscene) or ../shared/peers/render.sh is missing; the render comparison did not run",
        );
        return;
    }
    let all = std::env::var("WRL_RENDER_CORPUS").is_ok_and(|v| v == "all");
    let size = std::env::var("WRL_RENDER_SIZE").unwrap_or_else(|_| "400x300".into());
    let (width, height) = size
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
        .expect("WRL_RENDER_SIZE is WIDTHxHEIGHT");
    let cache = std::env::temp_dir().join("wrl-render-view3dscene");
    std::fs::create_dir_all(&cache).expect("cache dir");
    let worst_dir = std::env::temp_dir().join("wrl-render-worst");
    std::fs::create_dir_all(&worst_dir).expect("worst dir");

    let valid: Vec<String> = common::expectations(&corpus)
        .into_iter()
        .filter(|e| e.expect == "valid")
        .map(|e| e.path)
        .collect();
    let files: Vec<&String> = if all {
        valid.iter().collect()
    } else {
        valid.iter().step_by(8).collect()
    };

    // (path, strict score, score with the edge tolerance, whether it has Text)
    let mut scores: Vec<(String, Score, Score, bool)> = Vec::new();
    let (mut blank, mut failed) = (0, 0);
    let mut unrendered: Vec<(String, String)> = Vec::new();
    for path in &files {
        let file = corpus.join(path);
        let peer = match view3dscene(&file, width, height, &cache) {
            Some(Peer::Picture(image)) => image,
            Some(Peer::Blank) => {
                blank += 1;
                continue;
            }
            Some(Peer::Failed) => {
                failed += 1;
                continue;
            }
            None => continue,
        };
        match ours(&corpus, &file, width, height) {
            Ok(ours) => {
                let (strict, score) = compare(&ours.image, &peer, &ours.background);
                let name = path.replace('/', "_").replace(".wrl", ".png");
                let _ =
                    std::fs::write(worst_dir.join(name), side_by_side(&ours.image, &peer).png());
                if all || !score.passes() {
                    let why = KNOWN
                        .iter()
                        .find(|(p, _)| p == path)
                        .map_or(String::new(), |(_, why)| {
                            format!(" (known difference: {why})")
                        });
                    common::report(&format!(
                        "{path}: IoU {:.3} (strict {:.3}), colour {:.1}{}{why}",
                        score.iou,
                        strict.iou,
                        score.color,
                        if score.passes() { "" } else { "  FAIL" }
                    ));
                }
                scores.push((path.to_string(), strict, score, ours.has_text));
            }
            Err(why) => unrendered.push((path.to_string(), why)),
        }
    }

    let compared = scores.len() + unrendered.len();
    let passed = scores.iter().filter(|s| s.2.passes()).count();
    let strict_passed = scores.iter().filter(|s| s.1.passes()).count();
    let percent = |n: usize, of: usize| 100.0 * n as f64 / of.max(1) as f64;
    let known_failing = scores
        .iter()
        .filter(|s| !s.2.passes() && KNOWN.iter().any(|(p, _)| *p == s.0))
        .count();
    common::report(&format!(
        "render vs view3dscene at {width}x{height}: {} files, {blank} blank and {failed} failed in view3dscene, {compared} compared, {passed} pass ({:.1} %; {strict_passed}, {:.1} %, without the edge tolerance), {known_failing} of the failing are known differences, {} not rendered by wrl",
        files.len(),
        percent(passed, compared),
        percent(strict_passed, compared),
        unrendered.len()
    ));
    let ious: Vec<f64> = scores.iter().map(|s| s.2.iou).collect();
    let colors: Vec<f64> = scores.iter().map(|s| s.2.color).collect();
    common::report(&bucket_line(
        "IoU",
        &ious,
        &[0.5, 0.8, 0.9, 0.95, 0.98, 0.99],
    ));
    common::report(&bucket_line(
        "colour",
        &colors,
        &[2.0, 5.0, 10.0, 20.0, 40.0],
    ));
    let text: Vec<_> = scores.iter().filter(|s| s.3).collect();
    common::report(&format!(
        "with Text: {} of {} pass; without Text: {} of {} pass",
        text.iter().filter(|s| s.2.passes()).count(),
        text.len(),
        passed - text.iter().filter(|s| s.2.passes()).count(),
        compared - text.len()
    ));
    for (path, why) in &unrendered {
        common::report(&format!("not rendered: {path}: {why}"));
    }
    let mut worst = scores.clone();
    worst.sort_by(|a, b| {
        let key = |s: &Score| (s.iou - 0.95).min(0.0) * 100.0 - (s.color - 10.0).max(0.0);
        key(&a.2).total_cmp(&key(&b.2))
    });
    common::report(
        "worst ten (side by side, ours left, in the temporary wrl-render-worst folder):",
    );
    for (path, _, score, _) in worst.iter().take(10) {
        common::report(&format!(
            "  {path}: IoU {:.3}, colour {:.1}",
            score.iou, score.color
        ));
    }
    common::report(&format!(
        "{passed} of {compared} pass ({:.1} %); target 90 %, floor {:.0} %",
        percent(passed, compared),
        100.0 * MIN_AGREEING
    ));
    assert!(
        passed as f64 >= MIN_AGREEING * compared as f64,
        "{passed} of {compared} scenes agree with view3dscene; at least {:.0} % must",
        100.0 * MIN_AGREEING
    );
}
