//! `wrl stats FILE [--json]`: what a scene holds and draws: node counts by type, Shapes,
//! meshes, triangles, line segments, points, surface area and bounding box in world space, and
//! what was skipped and why.

use crate::io::{InputArgs, Output};
use crate::report::{ReportArgs, Reporter};
use crate::resolve::{ResolveArgs, resolve_world};
use crate::tessellate::{Failure, GeometryArgs, release, tessellate};
use crate::{Outcome, io};
use std::collections::BTreeMap;
use vrml_geometry::Tessellation;
use vrml_runtime::Scene;

/// Arguments of `wrl stats`.
#[derive(clap::Args)]
pub struct Args {
    /// The file (`-` reads standard input).
    file: String,
    /// Print JSON: `nodes` (type name to count), `shapes`, `instances`, `meshes`, `triangles`,
    /// `segments`, `points`, `area`, `bbox` ([minx, miny, minz, maxx, maxy, maxz], or null),
    /// `skipped` (type, reason, places) and `warnings`.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    geometry: GeometryArgs,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    resolve: ResolveArgs,
}

/// Print the statistics of one file.
pub fn run(args: &Args) -> Outcome {
    let options = args.input.options();
    let mut reporter = Reporter::new(&ReportArgs::default());
    let mut input = match io::read(&args.file, &options, &mut reporter) {
        Ok(input) => input,
        Err(outcome) => return outcome,
    };
    let (document, found) = match input.parse(&options, &mut reporter) {
        Ok(parsed) => parsed,
        Err(outcome) => return outcome,
    };
    let main = (input.name.as_str(), input.text.as_str());
    let (resolved, inlined) = match resolve_world(&input, &document, &args.resolve, &options) {
        Ok(world) => world,
        Err(e) => return reporter.unresolved(main, &found, &e),
    };
    // The Inline worlds: what could not be read is a warning (its Inline is skipped); errors in
    // an inlined file are errors of the scene.
    let all = found.iter().chain(&resolved.warnings).chain(&inlined);
    reporter.report(main, &resolved.sources, all);
    let found_count = found.len();
    if inlined.iter().any(|d| d.is_error()) {
        return Outcome::Errors;
    }
    // As in `wrl convert`: the tree and the text are let go of while the meshes are built.
    drop(document);
    drop(found);
    let released = release(&mut input);
    let mut tessellation = match tessellate(&resolved.scene, &args.geometry) {
        Ok(t) => t,
        Err(Failure::At(d)) => {
            let text = released.text(&input, &options);
            reporter.report((&input.name, &text), &resolved.sources, [&d]);
            return Outcome::Errors;
        }
        Err(Failure::Scene(message)) => {
            eprintln!("{}: error: {message}", input.name);
            return Outcome::Errors;
        }
    };
    let warnings =
        found_count + resolved.warnings.len() + inlined.len() + tessellation.warnings.len();
    let text = if args.json {
        json(&input.name, &resolved.scene, &tessellation, warnings)
    } else {
        human(&input.name, &resolved.scene, &tessellation, warnings)
    };
    // The warnings may read the input again: the meshes are let go of first, so that a big
    // file's text and meshes are not held at once.
    let tessellation_warnings = std::mem::take(&mut tessellation.warnings);
    drop(tessellation);
    if !tessellation_warnings.is_empty() {
        let source = released.text(&input, &options);
        reporter.report(
            (&input.name, &source),
            &resolved.sources,
            &tessellation_warnings,
        );
    }
    match Output::plain(None).write(&text) {
        Ok(()) => Outcome::Clean,
        Err(outcome) => outcome,
    }
}

/// Every node of the resolved scene by type: a USE'd node once, a PROTO instance as the nodes
/// it expanded to (the hidden ones of its body included).
fn node_counts(scene: &Scene) -> BTreeMap<&str, usize> {
    let mut counts = BTreeMap::new();
    for (_, node) in scene.nodes() {
        *counts.entry(node.type_name()).or_insert(0) += 1;
    }
    counts
}

fn json(name: &str, scene: &Scene, t: &Tessellation, warnings: usize) -> String {
    use serde_json::{Value, json};
    let s = t.summary();
    let bbox = match s.bounds {
        Some([lo, hi]) => json!([lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]]),
        None => Value::Null,
    };
    let skipped: Vec<Value> = t
        .skipped
        .iter()
        .map(|k| json!({ "type": k.type_name, "reason": k.reason, "places": k.places }))
        .collect();
    let value = json!({
        "file": name,
        "nodes": node_counts(scene),
        "shapes": t.shapes,
        "instances": t.instances.len(),
        "meshes": t.meshes.len(),
        "triangles": s.triangles,
        "segments": s.segments,
        "points": s.points,
        "area": s.area,
        "bbox": bbox,
        "skipped": skipped,
        "warnings": warnings,
    });
    let mut text = serde_json::to_string_pretty(&value).expect("plain values serialise");
    text.push('\n');
    text
}

fn human(name: &str, scene: &Scene, t: &Tessellation, warnings: usize) -> String {
    let s = t.summary();
    let counts = node_counts(scene);
    let total: usize = counts.values().sum();
    let mut by_count: Vec<(&&str, &usize)> = counts.iter().collect();
    by_count.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    let list: Vec<String> = by_count.iter().map(|(k, v)| format!("{k} {v}")).collect();
    let mut out = format!("{name}\n");
    out += &format!("  nodes      {total} ({})\n", list.join(", "));
    out += &format!(
        "  shapes     {} place(s), {} drawn, {} mesh(es)\n",
        t.shapes,
        t.instances.len(),
        t.meshes.len()
    );
    out += &format!("  triangles  {}\n", s.triangles);
    out += &format!("  segments   {}\n", s.segments);
    out += &format!("  points     {}\n", s.points);
    out += &format!("  area       {}\n", s.area);
    match s.bounds {
        Some([lo, hi]) => {
            out += &format!(
                "  bbox       {} {} {} .. {} {} {}\n",
                lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]
            );
        }
        None => out += "  bbox       none (nothing is drawn)\n",
    }
    for k in &t.skipped {
        out += &format!(
            "  skipped    {} ({} place(s)): {}\n",
            k.type_name, k.places, k.reason
        );
    }
    out += &format!("  warnings   {warnings}\n");
    out
}
