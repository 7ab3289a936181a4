//! The replay page in a real browser: headless Chromium (Debian's `chromium`, WebGL through
//! SwiftShader) opens it from `file://`, the page writes its frame count into the DOM, its
//! screenshot is not blank, and another frame (`#frame=K`, what the slider sets) changes the
//! picture. Without chromium the test skips outside CI and fails under `CI=true`.

mod common;

use common::{repo, run};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Share of pixels that must differ from the page background (#f4f6f8) in a screenshot.
const MIN_DRAWN: f64 = 0.05;
/// Share of pixels that must change between frame 0 and a flight frame.
const MIN_CHANGED: f64 = 0.01;

fn tmp(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("lunar-leap-replay-browser-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The chromium binary (`CHROMIUM`, else `chromium` on PATH), if any.
fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join("chromium"))
            .find(|p| p.is_file())
    })
}

/// Headless chromium on `url` with `extra` (`--dump-dom`, `--screenshot=...`); its stdout.
fn browse(bin: &Path, url: &str, profile: &Path, extra: &[String]) -> String {
    let out = Command::new(bin)
        .args([
            "--headless",
            "--no-sandbox",
            "--enable-unsafe-swiftshader",
            "--use-angle=swiftshader",
            "--disable-extensions",
            "--no-first-run",
            "--window-size=960,640",
            "--virtual-time-budget=4000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium runs");
    assert!(
        out.status.success(),
        "chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// RGB pixels of a PNG.
fn pixels(path: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    let (w, h) = img.dimensions();
    (w, h, img.pixels().map(|p| p.0).collect())
}

/// The text of the element `id` in a dumped DOM.
fn element_text<'a>(dom: &'a str, id: &str) -> Option<&'a str> {
    let at = dom.find(&format!(r#"id="{id}""#))?;
    let rest = &dom[at..];
    let rest = &rest[rest.find('>')? + 1..];
    Some(&rest[..rest.find('<')?])
}

#[test]
fn page_loads_counts_its_frames_and_moves_in_chromium() {
    let Some(bin) = chromium() else {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "chromium not found under CI=true: .ci/run installs it (apt-get install chromium)"
        );
        eprintln!("skip: chromium not found (apt-get install chromium)");
        return;
    };
    let page = tmp("page.html");
    let points = repo("assets/mptg/default.toml");
    let o = run(&[
        "replay",
        "--main-points",
        points.to_str().unwrap(),
        "--task",
        "platform",
        "--jumps",
        "1",
        "--ghost",
        "mptg",
        "--out",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let frames = report["frames"].as_u64().unwrap();
    let url = format!("file://{}", page.canonicalize().unwrap().display());

    // the script ran: the frame count and the frame shown are in the DOM
    let dom = browse(
        &bin,
        &format!("{url}#frame=3"),
        &tmp("profile-dom"),
        &["--dump-dom".into()],
    );
    assert_eq!(
        element_text(&dom, "frame-count"),
        Some(frames.to_string().as_str()),
        "frame count not written by the page"
    );
    assert_eq!(element_text(&dom, "frame-index"), Some("3"));
    assert!(
        dom.contains(r#"data-ready="1""#),
        "page script did not finish"
    );
    // the page's own kinematics put every link where ours does
    let probe = element_text(&dom, "probe").expect("probe element");
    let shown: Vec<f64> = probe
        .split([';', ' '])
        .map(|x| x.parse().expect("probe number"))
        .collect();
    let html = std::fs::read_to_string(&page).unwrap();
    let json = html
        .split(r#"<script id="replay-data" type="application/json">"#)
        .nth(1)
        .and_then(|r| r.split("</script>").next())
        .unwrap();
    let scene: serde_json::Value = serde_json::from_str(json).unwrap();
    let env = lunar_env::JumpEnv::new(lunar_env::JumpSettings::for_task(lunar_env::Task::Platform))
        .unwrap();
    let model = env.world().model();
    let nq = model.nq;
    let q: Vec<f64> = scene["rollouts"][0]["q"].as_array().unwrap()[3 * nq..4 * nq]
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let mut data = lunar_dynamics::Data::new(model);
    lunar_dynamics::forward_kinematics_placements(model, &mut data, &q).unwrap();
    assert_eq!(shown.len(), 3 * model.bodies.len(), "{probe}");
    let worst = data
        .world_from_body
        .iter()
        .enumerate()
        .flat_map(|(b, x)| (0..3).map(move |a| (x.translation[a], 3 * b + a)))
        .map(|(want, i)| (shown[i] - want).abs())
        .fold(0.0f64, f64::max);
    println!("page kinematics vs ours at frame 3: within {worst:e} m");
    assert!(worst < 1e-5, "page kinematics off by {worst:e} m: {probe}");

    // a screenshot of frame 0 and of a frame in flight
    let flight = report["frames"].as_u64().unwrap() / 2;
    let mut shots = Vec::new();
    for (k, frame) in [0, flight].into_iter().enumerate() {
        let png = tmp(&format!("frame{k}.png"));
        browse(
            &bin,
            &format!("{url}#frame={frame}"),
            &tmp(&format!("profile-{k}")),
            &[format!("--screenshot={}", png.display())],
        );
        shots.push(pixels(&png));
    }
    let (w, h, a) = &shots[0];
    let (_, _, b) = &shots[1];
    let n = (*w as usize) * (*h as usize);
    let background = [0xf4, 0xf6, 0xf8];
    let drawn = a.iter().filter(|p| **p != background).count() as f64 / n as f64;
    let mut colours: Vec<[u8; 3]> = a.clone();
    colours.sort();
    colours.dedup();
    let changed = a.iter().zip(b).filter(|(p, q)| p != q).count() as f64 / n as f64;
    println!(
        "{w}×{h} px, {frames} frames: {:.1} % drawn, {} colours, {:.1} % changed from frame 0 to {flight}",
        100.0 * drawn,
        colours.len(),
        100.0 * changed
    );
    assert!(drawn > MIN_DRAWN, "screenshot blank: {drawn}");
    assert!(colours.len() > 50, "{} colours", colours.len());
    assert!(
        changed > MIN_CHANGED,
        "frame {flight} looks like frame 0: {changed}"
    );
}
