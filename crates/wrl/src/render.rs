//! `wrl render FILE -o OUT.png`: a picture of the scene, drawn by the software renderer.

use crate::io::InputArgs;
use crate::report::{ReportArgs, Reporter};
use crate::resolve::{ResolveArgs, loader, location, resolve_world};
use crate::{Outcome, io};
use std::time::Instant;
use vrml_render::{TextGlyphs, TextureMode, ViewpointChoice};

/// Arguments of `wrl render`.
#[derive(clap::Args)]
pub struct Args {
    /// The scene to draw (`-` reads standard input).
    file: String,
    /// The PNG file to write.
    #[arg(short, long, value_name = "OUT.png")]
    output: String,
    /// Picture size in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "800x600", value_parser = parse_size, value_name = "WxH")]
    size: (u32, u32),
    /// The Viewpoint to look from: its DEF name, or its number (from 0) in file order
    /// (default: the first Viewpoint, or the spec's default viewer when there is none).
    #[arg(long, value_name = "DEF|INDEX")]
    viewpoint: Option<String>,
    /// Frame the world bounding box, looking in the Viewpoint's direction.
    #[arg(long)]
    fit: bool,
    /// Samples per pixel for anti-aliasing: 1, 4, 9, 16, ... (a square number).
    #[arg(long, default_value_t = 4, value_name = "N")]
    samples: u32,
    /// Threads (0: every core; 1: none besides the main one).
    #[arg(long, default_value_t = 0, value_name = "N")]
    threads: usize,
    /// Multiply RGB textures by the Material's diffuse colour, as Castle Game Engine and X_ITE
    /// do, instead of replacing it as the spec says (Table 4.6).
    #[arg(long)]
    modulate: bool,
    /// Draw Text as view3dscene does: glyph bitmaps hinted at PIXELS per em (view3dscene: 20),
    /// magnified and blended, laid out in whole bitmap pixels; without it, the glyphs' outlines.
    #[arg(long, value_name = "PIXELS", value_parser = clap::value_parser!(u32).range(1..=vrml_geometry::text::MAX_PIXELS as i64))]
    texture_font: Option<u32>,
    /// Ambient light every lit shape receives besides its lights' (VRML97 has none: 0).
    #[arg(long, value_name = "INTENSITY")]
    ambient: Option<f32>,
    /// Draw as view3dscene does where the spec leaves the choice open or where it departs from
    /// the spec (vrml_render::Options::like_view3dscene: --modulate, --ambient 0.2,
    /// --texture-font 20, a dark grey sky, 2-pixel lines, white faces for missing panorama
    /// images, the near plane at 0.6 avatarSize); --ambient and --texture-font given too win.
    #[arg(long)]
    like_view3dscene: bool,
    /// Print how long each step took.
    #[arg(long)]
    time: bool,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    resolve: ResolveArgs,
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{text}` is not WIDTHxHEIGHT (for example 800x600)");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 {
        return Err(bad());
    }
    Ok((w, h))
}

/// Render one file.
pub fn run(args: &Args) -> Outcome {
    let start = Instant::now();
    let options = args.input.options();
    let mut reporter = Reporter::new(&ReportArgs::default());
    let input = match io::read(&args.file, &options, &mut reporter) {
        Ok(input) => input,
        Err(outcome) => return outcome,
    };
    let (document, found) = match input.parse(&options, &mut reporter) {
        Ok(parsed) => parsed,
        Err(outcome) => return outcome,
    };
    let main = (input.name.as_str(), input.text.as_str());
    // The Inline worlds are grafted into the scene (`vrml_runtime::inline`); an inlined file
    // with errors is reported and its Inline draws nothing, the rest is still drawn.
    let (resolved, inlined) = match resolve_world(&input, &document, &args.resolve, &options) {
        Ok(world) => world,
        Err(e) => return reporter.unresolved(main, &found, &e),
    };
    let inlined_errors = inlined.iter().any(|d| d.is_error());
    reporter.report(
        main,
        &resolved.sources,
        found.iter().chain(&resolved.warnings).chain(&inlined),
    );
    let read = start.elapsed();

    let viewpoint = match &args.viewpoint {
        None => ViewpointChoice::First,
        Some(v) => match v.parse::<usize>() {
            Ok(index) => ViewpointChoice::Index(index),
            Err(_) => ViewpointChoice::Def(v.clone()),
        },
    };
    let loader = loader(&input, &args.resolve);
    let location = location(&input);
    let mut render_options = vrml_render::Options {
        width: args.size.0,
        height: args.size.1,
        viewpoint: &viewpoint,
        fit: args.fit,
        samples: args.samples,
        threads: args.threads,
        loader: Some(&loader),
        location: &location,
        sources: &resolved.sources,
        texture_mode: if args.modulate {
            TextureMode::Modulate
        } else {
            TextureMode::Replace
        },
        text: args
            .texture_font
            .map_or(TextGlyphs::Outline, |pixels| TextGlyphs::TextureFont {
                pixels,
            }),
        global_ambient: args.ambient.unwrap_or(0.0),
        ..vrml_render::Options::default()
    };
    if args.like_view3dscene {
        render_options = render_options.like_view3dscene();
        // What was asked for on the command line wins over the preset.
        if let Some(pixels) = args.texture_font {
            render_options.text = TextGlyphs::TextureFont { pixels };
        }
        if let Some(ambient) = args.ambient {
            render_options.global_ambient = ambient;
        }
    }
    let scene = &resolved.scene;
    let tessellation = match vrml_geometry::tessellate(scene, &render_options.geometry) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{}: error: {e}", input.name);
            return Outcome::Errors;
        }
    };
    let tessellated = start.elapsed();
    let cpu_before = cpu_seconds();
    let rendered = match vrml_render::render_tessellation(scene, &tessellation, &render_options) {
        Ok(rendered) => rendered,
        Err(e) => {
            eprintln!("wrl render: {e}");
            return Outcome::Failed;
        }
    };
    let drawn = start.elapsed();
    let render_cpu = cpu_seconds()
        .zip(cpu_before)
        .map(|(after, before)| after - before);
    reporter.report(main, &resolved.sources, &rendered.warnings);
    let written = std::fs::File::create(&args.output)
        .map_err(|e| e.to_string())
        .and_then(|f| {
            rendered
                .image
                .write_png(std::io::BufWriter::new(f))
                .map_err(|e| e.to_string())
        });
    if let Err(e) = written {
        eprintln!("wrl render: cannot write {}: {e}", args.output);
        return Outcome::Failed;
    }
    if args.time {
        let s = rendered.stats;
        eprintln!(
            "wrl render: {} triangles, {} segments, {} points, {} lights, {} textures; read and resolve {:.3} s, tessellate {:.3} s, render {:.3} s{}, write {:.3} s",
            s.triangles,
            s.segments,
            s.points,
            s.lights,
            s.textures,
            read.as_secs_f64(),
            (tessellated - read).as_secs_f64(),
            (drawn - tessellated).as_secs_f64(),
            render_cpu.map_or(String::new(), |c| format!(" ({c:.2} s of CPU)")),
            (start.elapsed() - drawn).as_secs_f64(),
        );
    }
    if inlined_errors {
        eprintln!(
            "wrl render: wrote {}, without the Inline worlds whose files have errors",
            args.output
        );
        return Outcome::Errors;
    }
    Outcome::Clean
}

/// The CPU time of the whole process so far, every thread included, in seconds (Linux:
/// `/proc/self/stat`, in clock ticks of 1/100 s); `None` elsewhere. On a busy machine the wall
/// time of a step says little, its CPU time still says what it cost.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the parenthesised command name, from field 3 (state) on.
    let fields: Vec<&str> = stat.get(stat.rfind(')')? + 2..)?.split(' ').collect();
    let user: f64 = fields.get(11)?.parse().ok()?;
    let system: f64 = fields.get(12)?.parse().ok()?;
    Some((user + system) / 100.0)
}
