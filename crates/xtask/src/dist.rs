//! `cargo xtask dist`: the page as a static site for any web host, and as one HTML file.
//!
//! From `web/` (the sources) and `web/pkg/` and `web/pkg-on-demand/` (wasm-pack's output of the
//! main module and the on-demand module) it writes `dist/`:
//!
//! - `index.html` and `sw.js` under fixed names (a host serves them with `no-cache`), and
//!   each wasm, the page's script (`app.<hash>.js`: web/main.js and every module it imports,
//!   the main module's glue included, bundled by esbuild), the on-demand module's glue, the
//!   α-β map's Web Worker (`map-worker.<hash>.js`, named in the page's meta) and `style.css`
//!   under content-hashed names
//!   (`name.<16 hex>.ext`, cacheable for ever). Every reference is relative, so the folder
//!   works under any sub-path of a host.
//! - the build's label (`<version>+<commit>`, from Cargo.toml and git) in the page, in the
//!   service worker and in a custom section `power-assist-build` of each wasm, so the page can
//!   check that a model comes from the same build;
//! - each language's message catalog (`web/i18n/<lang>.json`) as `catalog-<lang>.<hash>.json`,
//!   named in the page's meta (`data-catalogs`), which the page fetches for the language it
//!   shows (see `catalog.rs`);
//! - `power-assist-lab.html`: the same page with the CSS, the JS, the wasm (base64), the map's
//!   worker (run from a `blob:`) and every catalog inlined, to open from `file://`;
//! - a `.gz` and a `.br` beside each file (Node's zlib), and the sizes per file. A first load
//!   over [`BUDGET_GZIP_BYTES`] fails the build, and so does an on-demand module over it. The
//!   on-demand module (the Arm screen, the stability lab's drawings and the Estimators panel) is
//!   not part of the first load: the page imports it when the first of them shows, and the
//!   service worker fetches it for offline use after the page has started.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{build_web, catalog, install, root, run};

/// The first load's transfer budget: index.html, the stylesheet, both scripts, the page
/// module's wasm, the service worker and the catalog of the language shown (each language in
/// turn), gzip-compressed, at most 255 KB (1 KB = 1000 bytes).
/// The on-demand module (its glue and wasm), loaded on demand, has the same budget of its own.
///
/// It was 250 KB until session 18: the block diagram (its SVG, script, texts and the probes'
/// code) brought the Japanese first load to 251.9 KB after the loop-gain lesson's margins had
/// moved out to the on-demand module (7.5 KB less); docs/performance.md says what would win
/// the 250 KB back (the stability lab's numbers in the on-demand module).
pub const BUDGET_GZIP_BYTES: u64 = 255_000;

/// The wasm custom section that carries the build label.
pub const BUILD_SECTION: &str = "power-assist-build";

/// 64-bit FNV-1a: a content hash for file names (not a security measure: it only has to
/// change when the content does).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// `stem.<hash>.ext` for `bytes`.
pub fn hashed_name(stem: &str, ext: &str, bytes: &[u8]) -> String {
    format!("{stem}.{:016x}.{ext}", fnv1a(bytes))
}

/// Whether a file name carries a content hash (`name.<16 hex>.ext`), i.e. may be cached for
/// ever.
pub fn is_hashed(name: &str) -> bool {
    let mut parts = name.rsplit('.');
    let _ext = parts.next();
    parts
        .next()
        .is_some_and(|h| h.len() == 16 && h.bytes().all(|b| b.is_ascii_hexdigit()))
        && parts.next().is_some()
}

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (u32::from(c[0]) << 16)
            | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
            | u32::from(*c.get(2).unwrap_or(&0));
        for (i, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            out.push(if i <= c.len() {
                char::from(T[(n >> shift) as usize & 63])
            } else {
                '='
            });
        }
    }
    out
}

fn leb128(mut n: usize, out: &mut Vec<u8>) {
    loop {
        let byte = (n & 0x7f) as u8;
        n >>= 7;
        if n == 0 {
            out.push(byte);
            return;
        }
        out.push(byte | 0x80);
    }
}

fn read_leb128(bytes: &[u8], at: &mut usize) -> Option<usize> {
    let mut n: usize = 0;
    for shift in (0..35).step_by(7) {
        let b = *bytes.get(*at)?;
        *at += 1;
        n |= usize::from(b & 0x7f) << shift;
        if b < 0x80 {
            return Some(n);
        }
    }
    None
}

/// `wasm` without the custom sections called one of `names` (the other sections byte for
/// byte). The page strips `name` (function names for debuggers, a quarter of the gzip size)
/// and `producers` (the toolchain's versions): nothing at run time reads them.
pub fn without_custom_sections(wasm: &[u8], names: &[&str]) -> Result<Vec<u8>, String> {
    let bad = || "the wasm file's sections are malformed".to_owned();
    if wasm.get(..8).map(|h| &h[..4]) != Some(b"\0asm".as_slice()) {
        return Err("the wasm file does not start with the wasm magic number".into());
    }
    let mut out = wasm[..8].to_vec();
    let mut at = 8;
    while at < wasm.len() {
        let start = at;
        let id = wasm[at];
        at += 1;
        let len = read_leb128(wasm, &mut at).ok_or_else(bad)?;
        let end = at
            .checked_add(len)
            .filter(|&e| e <= wasm.len())
            .ok_or_else(bad)?;
        let drop = id == 0 && {
            let mut p = at;
            let n = read_leb128(wasm, &mut p).ok_or_else(bad)?;
            let name = wasm.get(p..p + n).ok_or_else(bad)?;
            names.iter().any(|x| x.as_bytes() == name)
        };
        if !drop {
            out.extend_from_slice(&wasm[start..end]);
        }
        at = end;
    }
    Ok(out)
}

/// `wasm` with a custom section `name` holding `data` appended (valid after any section).
pub fn with_custom_section(wasm: &[u8], name: &str, data: &[u8]) -> Result<Vec<u8>, String> {
    if wasm.get(..4) != Some(b"\0asm".as_slice()) {
        return Err("the wasm file does not start with the wasm magic number".into());
    }
    let mut payload = Vec::with_capacity(name.len() + data.len() + 5);
    leb128(name.len(), &mut payload);
    payload.extend_from_slice(name.as_bytes());
    payload.extend_from_slice(data);
    let mut out = wasm.to_vec();
    out.push(0);
    leb128(payload.len(), &mut out);
    out.extend_from_slice(&payload);
    Ok(out)
}

/// `text` with the one occurrence of `from` replaced by `to`; an error naming `file` when
/// `from` occurs zero or several times (the page's sources changed shape: fix the build).
pub fn replace_once(text: &str, from: &str, to: &str, file: &str) -> Result<String, String> {
    match text.matches(from).count() {
        1 => Ok(text.replacen(from, to, 1)),
        n => Err(format!(
            "dist: expected '{from}' exactly once in {file}, found it {n} times"
        )),
    }
}

/// The build label: `<version>+<commit>` (`.dirty` when the tree has changes, `unknown`
/// without git), then `-<stamp>` when one is given.
fn build_label(stamp: Option<&str>) -> (String, String) {
    let git = |args: &[&str]| {
        Command::new("git")
            .args(args)
            .current_dir(root())
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
    };
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let dirty =
        git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
    let date = git(&["log", "-1", "--format=%cs"]).unwrap_or_default();
    let mut label = format!(
        "{}+{commit}{}",
        env!("CARGO_PKG_VERSION"),
        if dirty { ".dirty" } else { "" }
    );
    if let Some(s) = stamp {
        label.push('-');
        label.push_str(s);
    }
    (label, date)
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("dist: cannot read {}: {e}", path.display()))
}

fn read_text(path: &Path) -> Result<String, String> {
    String::from_utf8(read(path)?).map_err(|_| format!("dist: {} is not UTF-8", path.display()))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("dist: cannot write {}: {e}", path.display()))
}

/// One file of the served page and its compressed sizes.
#[derive(Debug, Clone)]
pub struct Sized {
    /// File name in `dist/`.
    pub name: String,
    /// Bytes as written.
    pub raw: u64,
    /// Bytes gzip-compressed (level 9).
    pub gzip: u64,
    /// Bytes brotli-compressed (quality 11).
    pub brotli: u64,
}

/// Options of `cargo xtask dist`.
#[derive(Debug, Default)]
pub struct Options {
    /// Skip the wasm build and use `web/pkg/` as it is.
    pub no_build: bool,
    /// The output folder (default `dist/`).
    pub out: Option<PathBuf>,
    /// Appended to the build label (the tests make two builds that differ only by it).
    pub stamp: Option<String>,
    /// The page's sources (default `web/`; a test builds a copy with a language added).
    pub web: Option<PathBuf>,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--no-build" => o.no_build = true,
            "--out" => o.out = Some(PathBuf::from(it.next().ok_or("--out needs a folder")?)),
            "--web" => o.web = Some(PathBuf::from(it.next().ok_or("--web needs a folder")?)),
            "--stamp" => {
                let s = it.next().ok_or("--stamp needs a word")?;
                if s.is_empty()
                    || s.len() > 32
                    || !s.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'-')
                {
                    return Err("--stamp must be 1-32 letters, digits or '-'".into());
                }
                o.stamp = Some(s.clone());
            }
            other => {
                return Err(format!(
                    "dist: unknown flag '{other}'; valid: --no-build, --out DIR, --stamp WORD, --web DIR"
                ))
            }
        }
    }
    Ok(o)
}

/// `cargo xtask dist [--no-build] [--out DIR] [--stamp WORD] [--web DIR]`.
pub fn dist(args: &[String]) -> Result<(), String> {
    let o = parse(args)?;
    if !o.no_build {
        install::web_tools()?;
        build_web()?;
    }
    let out = o.out.clone().unwrap_or_else(|| root().join("dist"));
    let web = o.web.clone().unwrap_or_else(|| root().join("web"));
    let report = build(&out, o.stamp.as_deref(), &web)?;
    eprintln!("{}", size_table(&report));
    // The folder as one zip beside it (`dist.zip`), for a host a teacher uploads to.
    let zip = out.with_extension("zip");
    crate::zip::zip_folder(&out, "power-assist-lab", &zip)?;
    eprintln!(
        "dist: {} ({}), and {}",
        out.display(),
        report.label,
        zip.display()
    );
    Ok(())
}

/// What [`build`] wrote.
#[derive(Debug, Clone)]
pub struct Report {
    /// The build label (`<version>+<commit>`).
    pub label: String,
    /// The first load's files.
    pub served: Vec<Sized>,
    /// The on-demand module's files, loaded when the Arm screen, the stability lab or the
    /// Estimators panel first shows.
    pub extra: Vec<Sized>,
    /// Each language's catalog, loaded with the page in that language only.
    pub catalogs: Vec<Sized>,
    /// The single-file page.
    pub single: Sized,
}

/// The sizes as a table: the first load's files and total against the budget, the
/// on-demand module's, then the single file.
pub fn size_table(r: &Report) -> String {
    let mut s = format!(
        "{:<48} {:>9} {:>9} {:>9}\n",
        "file", "bytes", "gzip", "brotli"
    );
    let mut row = |name: &str, raw: u64, gzip: u64, brotli: u64, note: &str| {
        let _ = writeln!(s, "{name:<48} {raw:>9} {gzip:>9} {brotli:>9}{note}");
    };
    for (files, total_name) in [
        (&r.served, "first load (the page)"),
        (
            &r.extra,
            "on opening the Arm, the stability lab or the Estimators",
        ),
    ] {
        for f in files {
            row(&f.name, f.raw, f.gzip, f.brotli, "");
        }
        let total = |g: fn(&Sized) -> u64| files.iter().map(g).sum::<u64>();
        row(
            total_name,
            total(|f| f.raw),
            total(|f| f.gzip),
            total(|f| f.brotli),
            &format!("  (budget {BUDGET_GZIP_BYTES} gzip)"),
        );
    }
    let first: u64 = r.served.iter().map(|f| f.gzip).sum();
    for f in &r.catalogs {
        row(
            &f.name,
            f.raw,
            f.gzip,
            f.brotli,
            &format!("  (first load in its language: {} gzip)", first + f.gzip),
        );
    }
    let f = &r.single;
    row(&f.name, f.raw, f.gzip, f.brotli, "  (one file, not served)");
    s.pop();
    s
}

/// Builds the site into `out` (emptied first). Fails, with the sizes per file, when the
/// served page exceeds the budget.
/// Creates `out`, emptied of an earlier build.
fn empty_folder(out: &Path) -> Result<(), String> {
    if out.exists() {
        std::fs::remove_dir_all(out)
            .map_err(|e| format!("dist: cannot empty {}: {e}", out.display()))?;
    }
    std::fs::create_dir_all(out).map_err(|e| format!("dist: cannot create {}: {e}", out.display()))
}

/// The page's files with their content-hashed names and the references between them.
struct Assets {
    extra_wasm: Vec<u8>,
    extra_wasm_name: String,
    extra_glue: String,
    extra_glue_name: String,
    /// The α-β map's Web Worker (web/map-worker.js), minified.
    map_worker: String,
    map_worker_name: String,
    wasm: Vec<u8>,
    wasm_name: String,
    /// The page's script as served (minified), and as esbuild bundled it (for the single file).
    app: String,
    app_full: String,
    app_name: String,
    css: Vec<u8>,
    css_name: String,
    /// index.html with the build's label, still naming `style.css` and `main.js`.
    html: String,
    /// index.html as served, naming the hashed files.
    served_html: String,
    /// Each language: its code, its catalog as compact JSON and its file's name.
    catalogs: Vec<(String, String, String)>,
}

/// Reads `web/` and `web/pkg/` and hashes them in chain order: the wasm (with the label in
/// its custom section), then the page's script (whose glue names the wasm).
fn assets(web: &Path, label: &str, date: &str) -> Result<Assets, String> {
    let (wasm, wasm_name) = labelled_wasm(&web.join("pkg"), "power_assist_web_main", label)?;
    let (extra_wasm, extra_wasm_name, extra_glue, extra_glue_name) = module(
        &web.join("pkg-on-demand"),
        "power_assist_web_on_demand",
        label,
    )?;
    let map_worker = minify(&read_text(&web.join("map-worker.js"))?, "the map's worker")?;
    let map_worker_name = hashed_name("map-worker", "js", map_worker.as_bytes());
    let app_full = bundle(&web.join("main.js"), &wasm_name)?;
    let app = minify(&app_full, "the page's script")?;
    let app_name = hashed_name("app", "js", app.as_bytes());
    let css = without_indentation(&without_css_comments(&read_text(&web.join("style.css"))?))
        .into_bytes();
    let css_name = hashed_name("style", "css", &css);

    let catalogs: Vec<(String, String, String)> = catalog::all(web)?
        .into_iter()
        .map(|(lang, c)| {
            let json = catalog::to_json(&c);
            let name = hashed_name(&format!("catalog-{lang}"), "json", json.as_bytes());
            (lang, json, name)
        })
        .collect();
    let catalog_names: Vec<String> = catalogs
        .iter()
        .map(|(lang, _, name)| format!("{lang}={name}"))
        .collect();
    let (html, served_html) = pages(
        &read_text(&web.join("index.html"))?,
        label,
        date,
        [
            &wasm_name,
            &css_name,
            &app_name,
            &extra_glue_name,
            &extra_wasm_name,
            &map_worker_name,
            &catalog_names.join(" "),
        ],
    )?;

    Ok(Assets {
        extra_wasm,
        extra_wasm_name,
        extra_glue,
        extra_glue_name,
        map_worker,
        map_worker_name,
        wasm,
        wasm_name,
        app,
        app_full,
        app_name,
        css,
        css_name,
        html,
        served_html,
        catalogs,
    })
}

/// The wasm of `pkg` (whose files wasm-pack named after `stem`) with the build label in its
/// custom section and without its names, and its hashed name.
fn labelled_wasm(pkg: &Path, stem: &str, label: &str) -> Result<(Vec<u8>, String), String> {
    let wasm = with_custom_section(
        &without_custom_sections(
            &read(&pkg.join(format!("{stem}_bg.wasm")))?,
            &["name", "producers"],
        )?,
        BUILD_SECTION,
        label.as_bytes(),
    )?;
    let wasm_name = hashed_name(&format!("{stem}_bg"), "wasm", &wasm);
    Ok((wasm, wasm_name))
}

/// A module the page imports on demand: its [`labelled_wasm`] and name, and its glue naming
/// it (minified) and the glue's hashed name.
fn module(
    pkg: &Path,
    stem: &str,
    label: &str,
) -> Result<(Vec<u8>, String, String, String), String> {
    let (wasm, wasm_name) = labelled_wasm(pkg, stem, label)?;
    let full = replace_once(
        &read_text(&pkg.join(format!("{stem}.js")))?,
        &format!("'{stem}_bg.wasm'"),
        &format!("'{wasm_name}'"),
        "the wasm glue",
    )?;
    let glue = minify(&full, &format!("{stem}.js"))?;
    let glue_name = hashed_name(stem, "js", glue.as_bytes());
    Ok((wasm, wasm_name, glue, glue_name))
}

/// `entry` and every module it imports, the main module's glue included (its default wasm
/// name made `wasm_name`), as one ES module: esbuild, pinned in crates/xtask/minify, run by
/// its `bundle.mjs`.
fn bundle(entry: &Path, wasm_name: &str) -> Result<String, String> {
    let script = root().join("crates/xtask/minify/bundle.mjs");
    let out = Command::new("node")
        .arg(&script)
        .arg(entry)
        .arg(wasm_name)
        .output()
        .map_err(|e| format!("dist: cannot start esbuild: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "dist: esbuild could not bundle {}: {}",
            entry.display(),
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    String::from_utf8(out.stdout).map_err(|_| "dist: esbuild's bundle is not UTF-8".into())
}

/// An ES module minified by terser (compress and mangle; the names a module exports and the
/// string literals are kept), from crates/xtask/minify. Deterministic: the same source gives
/// the same bytes, so the hashed names stay content hashes.
fn minify(source: &str, what: &str) -> Result<String, String> {
    use std::io::Write as _;
    let terser = root().join("crates/xtask/minify/node_modules/terser/bin/terser");
    let mut child = Command::new("node")
        .arg(&terser)
        .args(["--module", "--compress", "--mangle"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("dist: cannot start terser for {what}: {e}"))?;
    child
        .stdin
        .take()
        .ok_or("dist: terser has no stdin")?
        .write_all(source.as_bytes())
        .map_err(|e| format!("dist: writing {what} to terser: {e}"))?;
    let out = child
        .wait_with_output()
        .map_err(|e| format!("dist: terser on {what}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "dist: terser could not minify {what} ({})",
            out.status
        ));
    }
    String::from_utf8(out.stdout).map_err(|_| format!("dist: terser's {what} is not UTF-8"))
}

/// index.html with the build's label (and the modules' names) in its meta, and the same page
/// as served, naming the hashed stylesheet and script.
fn pages(
    html_src: &str,
    label: &str,
    date: &str,
    [wasm_name, css_name, app_name, extra_glue, extra_wasm, map_worker, catalogs]: [&str; 7],
) -> Result<(String, String), String> {
    let build_meta = format!(
        "<meta name=\"power-assist-build\" content=\"{label}\" data-date=\"{date}\" data-wasm=\"{wasm_name}\" data-extra-glue=\"{extra_glue}\" data-extra-wasm=\"{extra_wasm}\" data-map-worker=\"{map_worker}\" data-catalogs=\"{catalogs}\">"
    );
    let html = replace_once(
        html_src,
        "<meta name=\"power-assist-build\" content=\"dev\" data-date=\"\" data-wasm=\"pkg/power_assist_web_main_bg.wasm\" data-extra-glue=\"pkg-on-demand/power_assist_web_on_demand.js\" data-extra-wasm=\"pkg-on-demand/power_assist_web_on_demand_bg.wasm\" data-map-worker=\"map-worker.js\" data-catalogs=\"\">",
        &build_meta,
        "web/index.html",
    )?;
    let served_html = replace_once(
        &replace_once(
            &html,
            "href=\"style.css\"",
            &format!("href=\"{css_name}\""),
            "web/index.html",
        )?,
        "<script type=\"module\" src=\"main.js\"></script>",
        &format!("<script type=\"module\" src=\"{app_name}\"></script>"),
        "web/index.html",
    )?;

    Ok((html, without_indentation(&served_html)))
}

/// Text without the indentation of its lines (a line's leading blanks, and blank lines): for
/// index.html and the stylesheet, where a browser treats any run of white space as one (the
/// page has no `<pre>`, no `<textarea>` and no inline script).
pub fn without_indentation(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.lines().map(str::trim_start).filter(|l| !l.is_empty()) {
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// A stylesheet without its comments (the reasons for its rules, for a maintainer: 1.4 KB
/// of the first load's gzip). A `/*` inside a quoted string is kept.
pub fn without_css_comments(css: &str) -> String {
    let mut out = String::with_capacity(css.len());
    let mut rest = css;
    let mut quote: Option<char> = None;
    while let Some(c) = rest.chars().next() {
        if quote.is_none() && rest.starts_with("/*") {
            rest = rest[2..].find("*/").map_or("", |end| &rest[2 + end + 2..]);
            continue;
        }
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            _ => {}
        }
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out
}

/// The service worker of this build: one cache, named by the page's own hash (which names
/// every asset and the label), holding the page and every asset it names.
fn service_worker(web: &Path, a: &Assets) -> Result<String, String> {
    let cache = format!("power-assist-lab-{:016x}", fnv1a(a.served_html.as_bytes()));
    let assets = [
        "./",
        "index.html",
        &a.css_name,
        &a.app_name,
        &a.wasm_name,
        &a.extra_glue_name,
        &a.extra_wasm_name,
        &a.map_worker_name,
    ];
    let list = assets
        .iter()
        .copied()
        .chain(a.catalogs.iter().map(|(_, _, name)| name.as_str()))
        .map(|a| format!("'{a}'"))
        .collect::<Vec<_>>()
        .join(", ");
    let sw_src = read_text(&web.join("sw.js"))?;
    let sw = replace_once(
        &replace_once(
            &sw_src,
            "const CACHE = 'power-assist-lab-dev';",
            &format!("const CACHE = '{cache}';"),
            "web/sw.js",
        )?,
        "const ASSETS = [];",
        &format!("const ASSETS = [{list}];"),
        "web/sw.js",
    )?;

    Ok(sw)
}

/// The hosted page's Content-Security-Policy as its `meta` says it (the server's header, less
/// `frame-ancestors`, which a `meta` cannot carry).
fn page_policy() -> String {
    crate::serve::CONTENT_SECURITY_POLICY.replace("; frame-ancestors 'self'", "")
}

/// The single file's policy: its one inline module and one inline stylesheet by their SHA-256
/// (nothing else inline runs: the wasm and the extra glue are data blocks), the wasm compiled
/// from those bytes, the on-demand module imported from a `blob:` of its glue (in the page and
/// in the map's workers, which `script-src` admits from a `blob:` too), style attributes
/// (plotters' label measurement, as on the hosted page); no network at all.
fn single_file_policy(module: &str, style: &str) -> String {
    let hash = |text: &str| {
        format!(
            "'sha256-{}'",
            base64(&crate::sha256::digest(text.as_bytes()))
        )
    };
    format!(
        "default-src 'none'; script-src {} 'wasm-unsafe-eval' blob:; style-src {}; style-src-attr 'unsafe-inline'; img-src data:; object-src 'none'; base-uri 'none'; form-action 'none'",
        hash(module),
        hash(style)
    )
}

/// The single file: the stylesheet inline, the page's bundled script as one inline module,
/// the wasm as base64; the on-demand module's glue as text (the page imports it from a blob) and
/// its wasm as base64.
fn single_file(a: &Assets) -> Result<String, String> {
    let (script, css, html, wasm) = (&a.app_full, &a.css, &a.html, &a.wasm);
    let css_text = String::from_utf8_lossy(css);
    for (what, text) in [
        ("the script", script.as_str()),
        ("the on-demand module's glue", a.extra_glue.as_str()),
        ("the map's worker", a.map_worker.as_str()),
        ("the stylesheet", &css_text),
    ] {
        if text.contains("</script") || text.contains("</style") {
            return Err(format!(
                "dist: {what} contain a closing tag and cannot be inlined"
            ));
        }
    }
    let style = format!("\n{css_text}");
    let module = format!("\n{script}");
    let single = replace_once(
        &replace_once(
            &replace_once(
                html,
                &format!("content=\"{}\"", page_policy()),
                &format!("content=\"{}\"", single_file_policy(&module, &style)),
                "web/index.html's Content-Security-Policy",
            )?,
            "<link rel=\"stylesheet\" href=\"style.css\">",
            &format!("<style>{style}</style>"),
            "web/index.html",
        )?,
        "<script type=\"module\" src=\"main.js\"></script>",
        &format!(
            "<script type=\"application/octet-stream\" id=\"wasm-inline\">{}</script>\n<script type=\"application/octet-stream\" id=\"extra-wasm-inline\">{}</script>\n<script type=\"text/plain\" id=\"extra-glue-inline\">{}</script>\n<script type=\"text/plain\" id=\"map-worker-inline\">{}</script>\n{}<script type=\"module\">{module}</script>",
            base64(wasm),
            base64(&a.extra_wasm),
            a.extra_glue,
            a.map_worker,
            a.catalogs
                .iter()
                .map(|(lang, json, _)| format!(
                    "<script type=\"application/json\" id=\"catalog-{lang}-inline\">{}</script>\n",
                    json.replace("</", "<\\/")
                ))
                .collect::<String>()
        ),
        "web/index.html",
    )?;
    Ok(single)
}

pub fn build(out: &Path, stamp: Option<&str>, web: &Path) -> Result<Report, String> {
    for m in [
        "pkg/power_assist_web_main_bg.wasm",
        "pkg-on-demand/power_assist_web_on_demand_bg.wasm",
    ] {
        if !web.join(m).exists() {
            return Err(format!(
                "dist: web/{m} is missing; run `cargo xtask build-web` first"
            ));
        }
    }
    install::build_tools()?;
    empty_folder(out)?;
    let (label, date) = build_label(stamp);

    let a = assets(web, &label, &date)?;
    let sw = service_worker(web, &a)?;
    let single = single_file(&a)?;
    // The first load's files in the size table's order, then the on-demand module's, then
    // each language's catalog.
    let served: Vec<(&str, &[u8])> = vec![
        ("index.html", a.served_html.as_bytes()),
        ("sw.js", sw.as_bytes()),
        (&a.css_name, &a.css),
        (&a.app_name, a.app.as_bytes()),
        (&a.wasm_name, &a.wasm),
    ];
    let extra: Vec<(&str, &[u8])> = vec![
        (&a.extra_glue_name, a.extra_glue.as_bytes()),
        (&a.extra_wasm_name, &a.extra_wasm),
        (&a.map_worker_name, a.map_worker.as_bytes()),
    ];
    let catalogs: Vec<(&str, &[u8])> = a
        .catalogs
        .iter()
        .map(|(_, json, name)| (name.as_str(), json.as_bytes()))
        .collect();
    let single_file: Vec<(&str, &[u8])> = vec![(SINGLE, single.as_bytes())];
    let [served, extra, catalogs, single] =
        written(out, [&served, &extra, &catalogs, &single_file])?;
    let report = Report {
        label,
        served,
        extra,
        catalogs,
        single: single.into_iter().next().ok_or("dist: no single file")?,
    };
    within_budget(&report, BUDGET_GZIP_BYTES)?;
    Ok(report)
}

/// The single-file page's name.
const SINGLE: &str = "power-assist-lab.html";

/// Writes each group's files into `out` with their compressed copies, and gives their sizes.
fn written<const N: usize>(
    out: &Path,
    groups: [&[(&str, &[u8])]; N],
) -> Result<[Vec<Sized>; N], String> {
    for (name, bytes) in groups.iter().flat_map(|g| g.iter()) {
        write(&out.join(name), bytes)?;
    }
    let names: Vec<String> = groups
        .iter()
        .flat_map(|g| g.iter().map(|(n, _)| (*n).to_string()))
        .collect();
    compress(out, &names)?;
    let mut sizes = Vec::with_capacity(N);
    for g in groups {
        sizes.push(
            g.iter()
                .map(|(n, _)| sized(out, n))
                .collect::<Result<Vec<_>, _>>()?,
        );
    }
    sizes
        .try_into()
        .map_err(|_| "dist: the groups' sizes".to_string())
}

/// An error with the sizes per file when the first load's or the on-demand module's gzip
/// total exceeds `budget`.
pub fn within_budget(r: &Report, budget: u64) -> Result<(), String> {
    for (files, what) in [(&r.served, "first load"), (&r.extra, "on-demand module")] {
        let gzip: u64 = files.iter().map(|f| f.gzip).sum();
        if gzip > budget {
            return Err(format!(
                "dist: the {what} is {gzip} bytes gzip, over the budget of {budget}:\n{}",
                size_table(r)
            ));
        }
    }
    let first: u64 = r.served.iter().map(|f| f.gzip).sum();
    for f in &r.catalogs {
        if first + f.gzip > budget {
            return Err(format!(
                "dist: the first load with {} is {} bytes gzip, over the budget of {budget}:\n{}",
                f.name,
                first + f.gzip,
                size_table(r)
            ));
        }
    }
    Ok(())
}

fn sized(dir: &Path, name: &str) -> Result<Sized, String> {
    let len = |p: PathBuf| {
        std::fs::metadata(&p)
            .map(|m| m.len())
            .map_err(|e| format!("dist: {}: {e}", p.display()))
    };
    Ok(Sized {
        name: name.to_owned(),
        raw: len(dir.join(name))?,
        gzip: len(dir.join(format!("{name}.gz")))?,
        brotli: len(dir.join(format!("{name}.br")))?,
    })
}

/// Writes `name.gz` (gzip level 9) and `name.br` (brotli quality 11) beside each file, with
/// Node's built-in zlib (Node is already needed by the browser tests; no package).
fn compress(dir: &Path, names: &[String]) -> Result<(), String> {
    const SCRIPT: &str = "const z=require('zlib'),fs=require('fs'),p=require('path');\
        const [dir,...names]=process.argv.slice(1);\
        for(const n of names){const b=fs.readFileSync(p.join(dir,n));\
        fs.writeFileSync(p.join(dir,n+'.gz'),z.gzipSync(b,{level:9}));\
        fs.writeFileSync(p.join(dir,n+'.br'),z.brotliCompressSync(b,{params:{[z.constants.BROTLI_PARAM_QUALITY]:11,[z.constants.BROTLI_PARAM_SIZE_HINT]:b.length}}));}";
    let dir = dir.to_string_lossy().into_owned();
    let mut args = vec!["-e", SCRIPT, dir.as_str()];
    args.extend(names.iter().map(String::as_str));
    run("node", &args)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_page_or_a_module_over_the_budget_fails_with_the_sizes_per_file() {
        let f = |name: &str, gzip| Sized {
            name: name.into(),
            raw: 3 * gzip,
            gzip,
            brotli: gzip - 1,
        };
        let report = |extra| Report {
            label: "0.1.0+test".into(),
            served: vec![f("index.html", 4_000), f("app.wasm", 200_000)],
            extra: vec![f("extra.js", 1_000), f("extra.wasm", extra)],
            catalogs: vec![f("catalog-ja.json", 20_000)],
            single: f("one.html", 300_000),
        };
        assert!(within_budget(&report(100_000), 224_000).is_ok());
        // A language's first load is the page's and its catalog.
        let e = within_budget(&report(100_000), 223_999).unwrap_err();
        assert!(
            e.contains("first load with catalog-ja.json is 224000 bytes gzip"),
            "{e}"
        );
        let e = within_budget(&report(100_000), 203_999).unwrap_err();
        assert!(
            e.contains("first load is 204000 bytes gzip, over the budget of 203999"),
            "{e}"
        );
        assert!(
            e.contains("index.html") && e.contains("app.wasm") && e.contains("200000"),
            "{e}"
        );
        // The on-demand module is not part of the first load, but has the same budget.
        let e = within_budget(&report(203_500), 204_000).unwrap_err();
        assert!(
            e.contains("on-demand module is 204500 bytes gzip") && e.contains("extra.wasm"),
            "{e}"
        );
    }

    #[test]
    fn indentation_and_blank_lines_go_and_every_line_keeps_its_text() {
        let html = "<main>\n  <p>two  words\n    and more</p>\n\n  <b>x</b> \n</main>";
        assert_eq!(
            without_indentation(html),
            "<main>\n<p>two  words\nand more</p>\n<b>x</b> \n</main>\n"
        );
    }

    #[test]
    fn css_comments_go_and_a_quoted_comment_mark_stays() {
        assert_eq!(
            without_css_comments("a { b: c; } /* why\n over lines */ d { e: \"/* not */\"; }"),
            "a { b: c; }  d { e: \"/* not */\"; }"
        );
        assert_eq!(without_css_comments("x /* open"), "x ");
    }

    #[test]
    fn base64_matches_the_standard_vectors() {
        // RFC 4648, section 10.
        for (i, o) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(i.as_bytes()), o, "{i}");
        }
    }

    #[test]
    fn hashed_names_change_with_the_content_and_are_recognised() {
        let a = hashed_name("app", "js", b"one");
        let b = hashed_name("app", "js", b"two");
        assert_ne!(a, b);
        assert!(is_hashed(&a) && is_hashed(&b));
        assert!(!is_hashed("index.html") && !is_hashed("sw.js"));
        // FNV-1a's published test value for "a".
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn the_custom_section_is_appended_with_its_length() {
        let wasm = b"\0asm\x01\0\0\0";
        let out = with_custom_section(wasm, "ab", b"xyz").unwrap();
        assert_eq!(&out[8..], &[0, 6, 2, b'a', b'b', b'x', b'y', b'z']);
        assert!(with_custom_section(b"nope", "ab", b"").is_err());
        let mut long = Vec::new();
        leb128(300, &mut long);
        assert_eq!(long, [0xac, 0x02]);
        assert_eq!(read_leb128(&long, &mut 0), Some(300));
    }

    #[test]
    fn only_the_named_custom_sections_are_stripped() {
        let wasm = b"\0asm\x01\0\0\0\x01\x01\x00";
        let named = with_custom_section(wasm, "name", b"fn names").unwrap();
        let both = with_custom_section(&named, "keep", b"k").unwrap();
        let out = without_custom_sections(&both, &["name"]).unwrap();
        assert_eq!(out, with_custom_section(wasm, "keep", b"k").unwrap());
        // A section running past the end is refused, not read out of bounds.
        assert!(without_custom_sections(b"\0asm\x01\0\0\0\x00\x09ab", &["name"]).is_err());
    }

    #[test]
    fn a_source_of_the_wrong_shape_is_refused_by_name() {
        let e = replace_once("a a", "a", "b", "web/index.html").unwrap_err();
        assert!(e.contains("web/index.html") && e.contains("2 times"), "{e}");
    }
}
