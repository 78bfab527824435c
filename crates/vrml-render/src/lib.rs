//! A software renderer for VRML97 scenes: a PNG of any scene, without a GPU, a display or a C
//! library.
//!
//! ```
//! let text = "#VRML V2.0 utf8
//! Viewpoint { position 0 0 6 }
//! Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box {} }";
//! let document = vrml_parser::parse(text).unwrap();
//! let scene = vrml_runtime::resolve(&document, &Default::default()).unwrap().scene;
//! let options = vrml_render::Options { width: 64, height: 48, ..Default::default() };
//! let rendered = vrml_render::render(&scene, &options).unwrap();
//! // The headlight faces the front of the box: its full diffuse colour, on a black sky.
//! assert_eq!(rendered.image.pixel(32, 24), [255, 0, 0]);
//! assert_eq!(rendered.image.pixel(0, 0), [0, 0, 0]);
//! let png: Vec<u8> = rendered.image.png();
//! assert!(png.starts_with(b"\x89PNG"));
//! ```
//!
//! [`render`] tessellates the scene with `vrml_geometry` and draws it; [`render_tessellation`]
//! draws a tessellation the caller has already made. Both take the lights, the bindable nodes
//! (Viewpoint, NavigationInfo, Background, Fog) and the textures from the scene.
//!
//! # Guarantees
//! * The camera is the first Viewpoint in file order (4.6.10), or the one chosen by DEF name or
//!   number, or the spec's default viewer; [`Options::fit`] frames the world bounding box.
//!   fieldOfView is the angle of the smaller picture dimension (6.53); the near plane is
//!   NavigationInfo `avatarSize[0] / 2`, the far plane `visibilityLimit` (6.29).
//! * The lighting model of 4.14 evaluated at every sample (Phong shading, the spec's ideal):
//!   the headlight as NavigationInfo says, DirectionalLight only within its parent group,
//!   PointLight and SpotLight everywhere within their radius, with attenuation and the spot
//!   cone of Table 4.7, measured in the light's own coordinates; Material ambient, diffuse,
//!   specular, emissive and shininess; Color replacing the diffuse colour; unlit shapes when
//!   there is no Material (Table 4.5); two-sided lighting for `solid FALSE`.
//! * Textures (Tables 4.5 and 4.6 by component count): ImageTexture PNG, JPEG and GIF (which
//!   4.6.11.2 recommends) read through the sandboxed [`Loader`] and decoded by
//!   `vrml_geometry::image` (the `png`, `zune-jpeg` and `gif` crates; the glTF writer reads
//!   every file the same way), PixelTexture, TextureTransform, repeat and clamp, bilinear
//!   filtering, and mipmaps (trilinear) where a texture is seen smaller than its texels.
//! * Transparency (Material and texture alpha) blended back to front, by triangle, over the
//!   opaque picture; lines and points unlit, in their Color, the emissiveColor, or white.
//! * Background sky and ground gradients and panorama images; Fog, LINEAR and EXPONENTIAL, on
//!   everything but the Background.
//! * A depth buffer with exact integer edge functions (shared edges are drawn once), clipping
//!   at the near plane, [`Options::samples`] samples per pixel averaged (supersampling), and
//!   tiles drawn on every core. The same picture whatever the thread count.
//! * Inline worlds (6.25) are drawn once `vrml_runtime::inline` has grafted them into the
//!   scene (the renderer reads no scene file itself): their lights light as they would in place
//!   (a DirectionalLight at an inlined file's root lights that world, below the Group standing
//!   for the Inline), their bindable nodes are never bound (4.6.10: nothing below a Group of
//!   [`Scene::inlined`] is a candidate), and their textures' relative URLs are resolved against
//!   their own files ([`Options::sources`]). An Inline left in the scene draws nothing.
//! * Bad input never panics: a texture that cannot be read, a bad field value, a missing
//!   Viewpoint chosen by name give a warning or an error naming the node and its place; every
//!   limit is an [`Options`] field.
//!
//! # Limitations
//! * MovieTexture is not drawn (with a warning); only the first frame of an animated GIF.
//! * LOD draws level 0 (as the geometry crate does), so lights inside other LOD levels are left
//!   out too. Billboards turn toward the camera (6.6; the Shapes below them, not the lights).
//! * Transparent triangles are sorted by their centres, not split where they cross.
//! * Mipmap levels are picked by the footprint of the sample (isotropic): a texture seen at a
//!   grazing angle is blurred along the steep direction, as with OpenGL's trilinear filter.
//! * Events: only what ProximitySensors send at load time is followed (heads-up displays);
//!   no Script is run, TimeSensors are not started (see `events`).

#![forbid(unsafe_code)]

mod background;
mod billboard;
mod bind;
mod camera;
mod draw;
mod events;
mod fog;
mod gather;
mod image;
mod light;
mod raster;
mod shade;
mod text;
mod texture;
mod threads;
mod traverse;

pub use camera::{Camera, ViewpointChoice};
pub use events::first_events;
/// The math types of [`Camera`] and [`Rendered::bounds`].
pub use glam;
pub use image::Image;
pub use shade::TextureMode;
pub use text::TextGlyphs;
pub use texture::Texture;

use vrml_parser::{Code, Severity};
use vrml_runtime::{Diagnostic, Loader, Node, Scene};

/// Why a picture could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RenderError {
    /// The scene could not be tessellated (a limit of [`vrml_geometry::Options`]).
    #[error(transparent)]
    Geometry(#[from] vrml_geometry::Error),
    /// The picture size is 0 or over [`Options::max_samples`].
    #[error(
        "a picture of {width} x {height} pixels with {samples} samples each is not possible (at least 1 x 1, at most {max} samples in all: Options::max_samples)"
    )]
    Size {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Samples per pixel.
        samples: u32,
        /// The limit.
        max: u64,
    },
    /// [`Options::samples`] is not a square number from 1 to 64.
    #[error("samples per pixel must be a square number from 1 to 64 (1, 4, 9, 16, ...), not {0}")]
    Samples(u32),
    /// The Viewpoint asked for is not in the scene.
    #[error("no Viewpoint {wanted} in the scene (its Viewpoints: {})", if known.is_empty() { "none".to_string() } else { known.join(", ") })]
    NoSuchViewpoint {
        /// The DEF name or number asked for.
        wanted: String,
        /// The scene's Viewpoints, numbered, with their DEF names.
        known: Vec<String>,
    },
}

/// Where the relative URLs of `node` are resolved: the location of the file it is written
/// in (4.5.3), the scene's own for nodes made by expansion or written in it.
pub(crate) fn base_location<'a>(node: &Node, options: &Options<'a>) -> &'a str {
    match node.location().map(|l| l.source.0) {
        Some(n) if n > 0 => options
            .sources
            .get(n as usize - 1)
            .map_or(options.location, |s| s.name.as_str()),
        _ => options.location,
    }
}

/// A warning of kind `code` about `node`, at its place in the source.
pub(crate) fn warning(code: Code, node: &Node, message: String) -> Diagnostic {
    Diagnostic {
        code,
        severity: Severity::Warning,
        message,
        location: node.location().unwrap_or_default(),
        labels: Vec::new(),
    }
}

/// What to draw and how. Every limit has a default far above real scenes.
#[derive(Clone)]
pub struct Options<'a> {
    /// Picture width in pixels (default 800).
    pub width: u32,
    /// Picture height in pixels (default 600).
    pub height: u32,
    /// The Viewpoint the picture is taken from (default the first one, 4.6.10).
    pub viewpoint: &'a ViewpointChoice,
    /// The near clipping plane's distance as a share of NavigationInfo `avatarSize[0]`
    /// (default 0.5: 6.29 recommends half the collision radius; view3dscene takes 0.6,
    /// Castle Game Engine's `RadiusToProjectionNear`). A value that is not positive and finite is
    /// taken as 0.5.
    pub near_plane: f32,
    /// Frame the world bounding box: keep the Viewpoint's direction and field of view, move
    /// the eye back along it until the box's bounding sphere fits (default false).
    pub fit: bool,
    /// Take the picture from this camera instead (default `None`).
    pub camera: Option<Camera>,
    /// Samples per pixel for anti-aliasing, a square number: 1, 4, 9, 16... (default 4: a 2 x 2
    /// grid in each pixel, averaged).
    pub samples: u32,
    /// Threads drawing tiles: 0 for every core (default), 1 for none besides the caller's.
    pub threads: usize,
    /// Reads ImageTexture files; `None` reads no file (textures are then left out, with a
    /// warning).
    pub loader: Option<&'a dyn Loader>,
    /// The scene's own location, against which the loader resolves relative URLs.
    pub location: &'a str,
    /// The other files the scene's nodes come from (`Resolved::sources`: EXTERNPROTO files and
    /// the files `vrml_runtime::inline` read), numbered as in the nodes' locations: a texture's
    /// relative URLs are resolved against the file it is written in (default none: every
    /// node's URLs against [`Options::location`]).
    pub sources: &'a [vrml_runtime::Source],
    /// How RGB textures combine with the Material (default the spec's [`TextureMode::Replace`]).
    pub texture_mode: TextureMode,
    /// How Text glyphs are drawn (default the spec's outlines, [`TextGlyphs::Outline`]).
    pub text: TextGlyphs,
    /// Ambient light every lit shape receives besides its lights' (default 0: VRML97 has no
    /// global ambient term, 4.14.4).
    pub global_ambient: f32,
    /// The sky colour when the scene binds no Background (default black, 6.5).
    pub default_background: [f32; 3],
    /// The colour of a Background panorama face whose image cannot be read: `None` (default)
    /// leaves the face empty, so the sky and ground show through (6.5: a face with no image is
    /// transparent); view3dscene paints it white, `Some([1.0; 3])`. The warning is given
    /// either way.
    pub missing_panorama: Option<[f32; 3]>,
    /// Width of IndexedLineSet lines, in pixels (default 1).
    pub line_width: f32,
    /// Size of PointSet points, in pixels (default 1).
    pub point_size: f32,
    /// Most samples in a picture, `width * height * samples` (default 2^28: a 4096 x 4096
    /// picture with 16 samples).
    pub max_samples: u64,
    /// Most pixels of one texture image (default 2^24, 4096 x 4096).
    pub max_texture_pixels: u64,
    /// Most places of the scene walked for lights and bindable nodes (default 10 million; a
    /// scene USE'ing groups in groups can have exponentially many places).
    pub max_places: usize,
    /// How the geometry is tessellated (sphere facets...) and its limits.
    pub geometry: vrml_geometry::Options,
}

const FIRST: ViewpointChoice = ViewpointChoice::First;

impl Default for Options<'_> {
    fn default() -> Self {
        Options {
            width: 800,
            height: 600,
            viewpoint: &FIRST,
            near_plane: 0.5,
            fit: false,
            camera: None,
            samples: 4,
            threads: 0,
            loader: None,
            location: "",
            sources: &[],
            texture_mode: TextureMode::Replace,
            text: TextGlyphs::Outline,
            global_ambient: 0.0,
            default_background: [0.0; 3],
            missing_panorama: None,
            line_width: 1.0,
            point_size: 1.0,
            max_samples: 1 << 28,
            max_texture_pixels: 1 << 24,
            max_places: 10_000_000,
            geometry: vrml_geometry::Options::default(),
        }
    }
}

impl Options<'_> {
    /// These options with every switch set as view3dscene (Castle Game Engine 7, the peer
    /// `tests/render_view3dscene.rs` compares with) draws where the spec leaves the choice open
    /// or where it departs from the spec: RGB textures multiplied by the diffuse colour, a
    /// global ambient of 0.2, a dark grey sky without Background, lines 2 and points 3 pixels
    /// wide, white panorama faces for missing images, the near plane at 0.6 × avatarSize[0],
    /// and Text from its 20-pixel texture font. The rest (size, samples, loader...) is kept.
    ///
    /// ```
    /// let options = vrml_render::Options::default().like_view3dscene();
    /// assert_eq!(options.text, vrml_render::TextGlyphs::TextureFont { pixels: 20 });
    /// assert_eq!((options.width, options.samples), (800, 4));
    /// ```
    pub fn like_view3dscene(self) -> Self {
        Options {
            texture_mode: TextureMode::Modulate,
            global_ambient: 0.2,
            default_background: [0.1, 0.1, 0.1],
            line_width: 2.0,
            point_size: 3.0,
            text: TextGlyphs::TextureFont { pixels: 20 },
            missing_panorama: Some([1.0; 3]),
            near_plane: 0.6,
            ..self
        }
    }
}

/// A rendered picture and what it was made with.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The picture.
    pub image: Image,
    /// The camera it was taken from.
    pub camera: Camera,
    /// What could not be drawn as the file says, each naming the node and its place.
    pub warnings: Vec<Diagnostic>,
    /// Counts of what was drawn.
    pub stats: Stats,
    /// The world bounding box of everything drawn (inlined files included), `[min, max]`;
    /// `None` when nothing is.
    pub bounds: Option<[glam::Vec3; 2]>,
}

/// Counts of what a render drew.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Triangles handed to the rasterizer.
    pub triangles: usize,
    /// Line segments.
    pub segments: usize,
    /// Points.
    pub points: usize,
    /// Lights that are on, the headlight included.
    pub lights: usize,
    /// Decoded textures.
    pub textures: usize,
}

/// Render `scene` into a picture. Inline worlds are drawn when `vrml_runtime::inline` has
/// grafted them into the scene (pass its `Resolved::sources` as [`Options::sources`]).
pub fn render(scene: &Scene, options: &Options) -> Result<Rendered, RenderError> {
    samples_per_axis(options)?;
    let tessellation = vrml_geometry::tessellate(scene, &options.geometry)?;
    render_tessellation(scene, &tessellation, options)
}

/// Render `scene` from its tessellation (for callers that have it already): the geometry of
/// `tessellation`, the lights, Viewpoints, Background and Fog of `scene`.
pub fn render_tessellation(
    scene: &Scene,
    tessellation: &vrml_geometry::Tessellation,
    options: &Options,
) -> Result<Rendered, RenderError> {
    samples_per_axis(options)?;
    let mut warnings = tessellation.warnings.clone();
    for skipped in &tessellation.skipped {
        // An Inline still in the scene is one that `vrml_runtime::inline` could not read (it
        // said why) or was not asked to read (then the caller chose to leave the worlds out).
        if skipped.type_name != "Inline" {
            warnings.push(warning(
                Code::Geometry,
                scene.node(skipped.node),
                format!("{} is not drawn: {}", skipped.type_name, skipped.reason),
            ));
        }
    }
    let bound = bind::bindables(scene, options.max_places);
    let lights = light::collect(scene, options.max_places);
    let mut textures = texture::Textures::new(options.loader, options.max_texture_pixels);
    let draw = gather::gather(
        (scene, tessellation),
        None,
        options,
        &lights,
        &mut textures,
        &mut warnings,
    );
    let camera = match options.camera {
        Some(camera) => camera,
        None => camera::choose(
            scene,
            &bound,
            (options.viewpoint, options.near_plane),
            options.fit,
            draw.bounds(),
            &mut warnings,
        )?,
    };
    // The world's first moment: what ProximitySensors holding the viewer and running
    // TimeSensors send as the world starts (heads-up displays, animations at their first
    // frame) sets the fields routed from them (`events`). The scene is then drawn as so edited.
    let events = events::first_events(scene, &camera, options.max_places);
    let edited = if events.is_empty() {
        None
    } else {
        let mut edited = scene.clone();
        for (node, field, value) in events {
            // An event into a field of another type, or into a Script, changes nothing here.
            let _ = edited.set_field(node, &field, value);
        }
        let moved = vrml_geometry::tessellate(&edited, &options.geometry)?;
        Some((edited, moved))
    };
    // Gathered again for the edited scene, or to turn Billboards toward the camera (which the
    // bounds of the first gathering chose). What this finds was said already.
    let billboards = |scene: &Scene, tessellation: &vrml_geometry::Tessellation| {
        tessellation
            .instances
            .iter()
            .any(|i| billboard::under_billboard(scene, &i.path))
    };
    let again = |scene: &Scene, tessellation| {
        let lights = light::collect(scene, options.max_places);
        let mut textures = texture::Textures::new(options.loader, options.max_texture_pixels);
        let mut said = Vec::new();
        let draw = gather::gather(
            (scene, tessellation),
            Some(&camera),
            options,
            &lights,
            &mut textures,
            &mut said,
        );
        (draw, lights)
    };
    let (scene, draw, mut lights) = match &edited {
        None if !billboards(scene, tessellation) => (scene, draw, lights),
        None => {
            let (draw, lights) = again(scene, tessellation);
            (scene, draw, lights)
        }
        Some((edited, moved)) => {
            let (draw, lights) = again(edited, moved);
            (edited, draw, lights)
        }
    };
    // The headlight (6.29), on unless the bound NavigationInfo turns it off.
    let headlight = bound.navigation_info.is_none_or(|nav| {
        scene
            .node(nav.node)
            .field("headlight")
            .and_then(|v| v.as_bool())
            != Some(false)
    });
    if headlight {
        lights.global.push(lights.lights.len() as u32);
        lights
            .lights
            .push(light::Light::headlight(camera.forward()));
    }
    let image = render_list(
        scene,
        &bound,
        &textures,
        &draw,
        &lights,
        camera,
        options,
        &mut warnings,
    )?;
    let stats = Stats {
        triangles: draw.meshes.iter().map(|m| m.triangles.len()).sum(),
        segments: draw.lines.iter().map(|l| l.segments.len()).sum(),
        points: draw.points.iter().map(|p| p.positions.len()).sum(),
        lights: lights.lights.len(),
        textures: draw.textures.len(),
    };
    Ok(Rendered {
        image,
        camera,
        warnings,
        stats,
        bounds: draw.bounds().map(|(min, max)| [min, max]),
    })
}

/// The scene's bound Background alone (sky, ground, panorama; the default background when it
/// binds none), seen from `camera`: what [`render`] draws behind the shapes, for compositing
/// and comparisons.
pub fn render_background(
    scene: &Scene,
    camera: Camera,
    options: &Options,
) -> Result<Rendered, RenderError> {
    let mut warnings = Vec::new();
    let bound = bind::bindables(scene, options.max_places);
    let textures = texture::Textures::new(options.loader, options.max_texture_pixels);
    let draw = draw::DrawList::default();
    let lights = light::SceneLights::default();
    let image = render_list(
        scene,
        &bound,
        &textures,
        &draw,
        &lights,
        camera,
        options,
        &mut warnings,
    )?;
    Ok(Rendered {
        image,
        camera,
        warnings,
        stats: Stats::default(),
        bounds: None,
    })
}

/// Check the picture size and sample count; the samples per axis.
fn samples_per_axis(options: &Options) -> Result<u32, RenderError> {
    let n = (options.samples as f64).sqrt().round() as u32;
    if !(1..=8).contains(&n) || n * n != options.samples {
        return Err(RenderError::Samples(options.samples));
    }
    let total = options.width as u64 * options.height as u64 * options.samples as u64;
    let too_wide = (options.width.max(options.height) as u64 * n as u64) > (1 << 19);
    if options.width == 0 || options.height == 0 || total > options.max_samples || too_wide {
        return Err(RenderError::Size {
            width: options.width,
            height: options.height,
            samples: options.samples,
            max: options.max_samples,
        });
    }
    Ok(n)
}

/// Draw `draw` (lit by `lights`) from `camera` with the scene's Background and Fog.
#[allow(clippy::too_many_arguments)]
fn render_list(
    scene: &Scene,
    bound: &bind::Bound,
    textures: &texture::Textures,
    draw: &draw::DrawList,
    lights: &light::SceneLights,
    camera: Camera,
    options: &Options,
    warnings: &mut Vec<Diagnostic>,
) -> Result<Image, RenderError> {
    let samples = samples_per_axis(options)?;
    let background = match bound.background {
        Some(b) => background::Background::from_node(
            scene.node(b.node),
            b.world,
            (textures, base_location(scene.node(b.node), options)),
            options.missing_panorama,
            warnings,
        ),
        None => background::Background::uniform(options.default_background.into()),
    };
    let fog = bound
        .fog
        .and_then(|f| fog::Fog::from_node(scene.node(f.node), f.world, warnings));
    let frame = raster::Frame {
        draw,
        projection: camera::Projection::new(
            &camera,
            options.width * samples,
            options.height * samples,
        ),
        shading: shade::Shading {
            lights: &lights.lights,
            global: &lights.global,
            textures: &draw.textures,
            texture_mode: options.texture_mode,
            global_ambient: options.global_ambient,
        },
        background: &background,
        fog,
        width: options.width,
        height: options.height,
        samples,
        threads: options.threads,
        line_width: options.line_width,
        point_size: options.point_size,
    };
    Ok(Image {
        width: options.width,
        height: options.height,
        rgb: raster::draw(&frame),
    })
}

#[cfg(test)]
mod tests;
