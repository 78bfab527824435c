//! `wrl mountain`: a complete scene around one FractMountain, expanded or (`--keep`) not.

use crate::{Outcome, io};
use std::io::IsTerminal;
use std::time::Instant;
use vrml_runtime::{Options, WriteOptions};

/// Arguments of `wrl mountain`.
#[derive(clap::Args)]
pub struct Args {
    /// 0: midpoint displacement on the triangle grid (the paper's method, an IndexedFaceSet);
    /// 1: diamond-square on an ElevationGrid (the paper's comparison).
    #[arg(long = "type", default_value_t = 0, value_name = "T")]
    kind: i32,
    /// Points per edge (rows of the triangle grid), >= 2; any n works, 2^k + 1 is the classic.
    #[arg(long, default_value_t = 129)]
    n: i32,
    /// Roughness, > 0: the displacement shrinks by 2^(-1/roughness) per level, so 1 is smooth
    /// (halving) and 2 is rough.
    #[arg(long, default_value_t = 1.2)]
    roughness: f32,
    /// Seed of the counter-based noise: the same seed gives the same mountain everywhere.
    #[arg(long, default_value_t = 1)]
    seed: i32,
    /// Paint the mountain by height: water blue, grass green, rock brown, snow white.
    #[arg(long)]
    colors: bool,
    /// Write the small unexpanded scene (with the FractMountain node) instead of its geometry.
    #[arg(long)]
    keep: bool,
    /// Where to write (default: standard output); `.gz` / `.wrz` are gzip-compressed.
    #[arg(short, long, value_name = "OUT")]
    output: Option<String>,
}

/// Write the scene.
pub fn run(args: &Args) -> Outcome {
    let scene = scene(args);
    if args.keep {
        return match io::write(args.output.as_deref(), &scene) {
            Ok(()) => Outcome::Clean,
            Err(outcome) => outcome,
        };
    }
    // Progress only for long work, and only on a terminal (quiet in pipes and scripts).
    let chatty = args.n >= 1025 && std::io::stderr().is_terminal();
    let start = Instant::now();
    if chatty {
        eprintln!(
            "wrl mountain: generating n = {} ({} points)...",
            args.n,
            points(args)
        );
    }
    let document = vrml_parser::parse(&scene).expect("the generated scene parses");
    let resolved = match vrml_runtime::resolve(&document, &Options::default()) {
        Ok(resolved) => resolved,
        Err(e) => {
            for d in &e.errors {
                eprint!("{}", d.render(("<mountain>", &scene), &e.sources));
            }
            return Outcome::Errors;
        }
    };
    if chatty {
        eprintln!(
            "wrl mountain: generated in {:.2} s; writing...",
            start.elapsed().as_secs_f64()
        );
    }
    let written = io::stream(args.output.as_deref(), |w| {
        vrml_runtime::write_to(&resolved.scene, &WriteOptions::default(), w)
    });
    if chatty {
        eprintln!(
            "wrl mountain: written in {:.2} s",
            start.elapsed().as_secs_f64()
        );
    }
    match written {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}

fn points(args: &Args) -> u64 {
    let n = args.n.max(0) as u64;
    if args.kind == 0 {
        n * (n + 1) / 2
    } else {
        n * n
    }
}

/// The unexpanded scene: viewpoint, navigation, lights, sky and the mountain.
fn scene(args: &Args) -> String {
    let side = (args.n.max(2) - 1) as f32;
    // The footprint: the right isosceles triangle (0,0)-(side,0)-(0,side) in x/z for type 0
    // (fractal.md section 1), the square side x side for type 1. Look at its centre from the
    // south-east, 30 degrees up, far enough to see all of it.
    let (cx, cz) = if args.kind == 0 {
        (side / 3.0, side / 3.0)
    } else {
        (side / 2.0, side / 2.0)
    };
    let target_y = 0.05 * side;
    let distance = 1.6 * side;
    let (yaw, pitch) = (std::f32::consts::FRAC_PI_4, -0.62f32);
    let (px, py, pz) = (
        cx + distance * pitch.cos() * yaw.sin(),
        target_y - distance * pitch.sin(),
        cz + distance * pitch.cos() * yaw.cos(),
    );
    let [ax, ay, az, angle] = look(yaw, pitch);
    let color = if args.colors {
        "1 1 1"
    } else {
        "0.62 0.56 0.47"
    };
    format!(
        "#VRML V2.0 utf8
# A fractal mountain (Sharifi et al., GRAPHITE 2004): FractMountain type {kind}, n {n},
# roughness {roughness}, seed {seed}. `wrl expand` generates its geometry; so does `wrl mountain`.
WorldInfo {{
  title \"Fractal mountain\"
  info [ \"FractMountain type {kind} n {n} roughness {roughness} seed {seed}\" \"wrl mountain\" ]
}}
NavigationInfo {{ type [ \"EXAMINE\" \"ANY\" ] headlight FALSE }}
Background {{
  skyColor [ 0.33 0.52 0.82, 0.62 0.76 0.92, 0.85 0.9 0.95 ]
  skyAngle [ 1.1 1.57 ]
  groundColor [ 0.25 0.25 0.25 ]
}}
DirectionalLight {{ direction -0.6 -0.7 -0.4 intensity 0.95 }}
DirectionalLight {{ direction 0.7 -0.3 0.6 intensity 0.35 }}
Viewpoint {{
  description \"overview\"
  position {px} {py} {pz}
  orientation {ax} {ay} {az} {angle}
}}
Shape {{
  appearance Appearance {{ material Material {{ diffuseColor {color} ambientIntensity 0.3 }} }}
  geometry FractMountain {{ type {kind} n {n} roughness {roughness} seed {seed} colorByHeight {colors} }}
}}
",
        kind = args.kind,
        n = args.n,
        roughness = args.roughness,
        seed = args.seed,
        colors = if args.colors { "TRUE" } else { "FALSE" },
    )
}

/// The SFRotation of a camera turned by `yaw` about +Y and then `pitch` about its own X
/// (VRML's viewer looks along -Z with +Y up, 6.53).
fn look(yaw: f32, pitch: f32) -> [f32; 4] {
    // Quaternions (w, x, y, z): q = q_yaw * q_pitch.
    let (sy, cy) = (yaw / 2.0).sin_cos();
    let (sp, cp) = (pitch / 2.0).sin_cos();
    let (w, x, y, z) = (cy * cp, cy * sp, sy * cp, -sy * sp);
    let angle = 2.0 * w.clamp(-1.0, 1.0).acos();
    let s = (1.0 - w * w).sqrt();
    if s < 1e-6 {
        [0.0, 0.0, 1.0, 0.0]
    } else {
        [x / s, y / s, z / s, angle]
    }
}
