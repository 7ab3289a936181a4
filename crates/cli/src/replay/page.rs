//! The replay page's HTML: a small layout and controls, the scene as JSON in
//! `<script id="replay-data" type="application/json">`, and the committed bundle of three.js
//! and `web/src/replay.js` (`web/dist/replay.js`, built by `npm run build` in `crates/cli/web`)
//! inlined, so the page opens from `file://` with no network.
//!
//! The page writes its frame count into `#frame-count` and the frame shown into
//! `#frame-index` once its script ran; `#frame=K` in the URL opens it paused at frame K.

use anyhow::Result;

use crate::replay::scene::ReplayScene;

/// The bundle: its first line records the three.js version and [`sources_hash`] of the
/// sources it was built from.
pub const BUNDLE: &str = include_str!("../../web/dist/replay.js");

/// The files under `crates/cli/web` the bundle is built from, in hash order (as
/// `web/build.mjs`'s `SOURCES`).
#[cfg(test)]
pub const SOURCES: [&str; 4] = [
    "src/replay.js",
    "build.mjs",
    "package.json",
    "package-lock.json",
];

/// FNV-1a 64 of `parts` in order, as 16 hex digits (the bundle header's `sources fnv1a64`).
#[cfg(test)]
pub fn sources_hash<'a>(parts: impl IntoIterator<Item = &'a [u8]>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for &b in part {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

/// The hash recorded in [`BUNDLE`]'s header, if it has one.
pub fn bundle_hash() -> Option<&'static str> {
    let header = BUNDLE.lines().next()?;
    let (_, rest) = header.split_once("sources fnv1a64 ")?;
    rest.split_whitespace().next()
}

/// `json` safe inside a `<script>` element: every `<` escaped (`\u003c`, still the same JSON).
fn script_safe(json: &str) -> String {
    json.replace('<', "\\u003c")
}

/// `text` escaped for HTML text content.
fn html_text(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

const STYLE: &str = "html,body{margin:0;height:100%;font:14px system-ui,sans-serif;background:#f4f6f8}\
#view{position:absolute;inset:0 0 64px 0}#view canvas{width:100%;height:100%;display:block}\
#bar{position:absolute;left:0;right:0;bottom:0;height:64px;display:flex;gap:10px;align-items:center;\
padding:0 12px;background:#fff;border-top:1px solid #ccd}#slider{flex:1}\
#hud{position:absolute;left:12px;top:10px;background:rgba(255,255,255,.85);padding:6px 10px;border-radius:6px}\
#stage{color:#fff;padding:2px 8px;border-radius:4px;font-weight:600}#ghost-label{color:#4a78c8}";

/// The whole page for `scene`.
pub fn html(scene: &ReplayScene) -> Result<String> {
    let json = script_safe(&serde_json::to_string(scene)?);
    let title = html_text(&scene.title);
    Ok(format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<meta name="viewport" content="width=device-width,initial-scale=1">
<style>{STYLE}</style></head>
<body>
<div id="view"></div>
<div id="hud"><div id="title"></div>
<div><span id="stage"></span> <span id="time"></span> · frame <span id="frame-index"></span> of <span id="frame-count"></span></div>
<div id="ghost-label"></div></div>
<div id="probe" hidden></div>
<div id="bar"><button id="play">play</button>
<input id="slider" type="range" min="0" max="0" value="0" step="1">
<label>speed <select id="speed"><option value="0.25">0.25×</option><option value="0.5">0.5×</option><option value="1" selected>1×</option><option value="2">2×</option><option value="4">4×</option></select></label>
<label>camera <select id="camera"><option value="follow">follow</option><option value="orbit">orbit</option></select></label></div>
<script id="replay-data" type="application/json">{json}</script>
<script>{BUNDLE}</script>
</body></html>
"#
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed bundle was built from the committed sources: edit `web/src/replay.js`
    /// (or bump three.js) without `npm run build` and this fails.
    #[test]
    fn bundle_is_built_from_the_committed_sources() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/web");
        let files: Vec<Vec<u8>> = SOURCES
            .iter()
            .map(|f| {
                std::fs::read(format!("{dir}/{f}")).unwrap_or_else(|e| panic!("{dir}/{f}: {e}"))
            })
            .collect();
        let want = sources_hash(files.iter().map(|f| f.as_slice()));
        assert_eq!(
            bundle_hash(),
            Some(want.as_str()),
            "web/dist/replay.js is stale: run `npm ci && npm run build` in crates/cli/web"
        );
        assert!(
            BUNDLE.len() < 1_000_000,
            "bundle {} bytes ≥ 1 MB",
            BUNDLE.len()
        );
        let lock = String::from_utf8_lossy(&files[3]).into_owned();
        let three = BUNDLE.lines().next().unwrap_or_default();
        assert!(
            three.contains("three 0.188.0") && lock.contains(r#""three": "0.188.0""#),
            "{three}"
        );
    }

    #[test]
    fn fnv1a64_matches_its_reference_values() {
        // the FNV reference test vectors
        assert_eq!(sources_hash([b"".as_slice()]), "cbf29ce484222325");
        assert_eq!(sources_hash([b"a".as_slice()]), "af63dc4c8601ec8c");
        assert_eq!(
            sources_hash([b"foo".as_slice()]),
            sources_hash([b"f".as_slice(), b"oo".as_slice()])
        );
    }

    #[test]
    fn json_cannot_close_its_script_element() {
        let s = script_safe(r#"{"title":"</script><b>"}"#);
        assert!(!s.contains('<'));
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert_eq!(v["title"], "</script><b>");
    }
}
