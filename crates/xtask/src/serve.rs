//! A small static file server for `dist/` (or any folder), bound to 127.0.0.1 only, with the
//! headers a host should send (docs/hosting.md): the MIME types the page needs (`.wasm` as
//! `application/wasm`, `.js` as a module script), `nosniff`, the precompressed `.br` or `.gz`
//! beside a file when the browser accepts it, `immutable` caching for content-hashed names
//! and `no-cache` for the rest, and the page's Content-Security-Policy. It is bounded: a
//! request head of at most 8 KiB that must arrive whole within 5 s (a deadline for the whole
//! head, not per read, so that a client trickling a byte at a time cannot hold a connection),
//! an answer given up after 10 s in which the client took none of it, 64 connections at once
//! (when all are taken, the one that has moved no data longest is let go for the new one), no
//! file outside the folder (symlinks resolved, the path percent-decoded before it is checked)
//! and no dotfile (nor a symlink to one).

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

use crate::{build_web, dist, install, root};

/// The MIME type for a file name.
pub fn mime(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "wasm" => "application/wasm",
        "json" => "application/json",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "csv" => "text/csv; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// The page's Content-Security-Policy, sent with every response and written into the page as
/// a `meta` (web/index.html; the single file carries its own, with its inline parts' hashes):
/// its own scripts, styles and wasm (`'wasm-unsafe-eval'` lets it compile them), its service
/// worker, and nothing else; no plugins, no `<base>`, no forms, no framing by other sites.
/// Style attributes are allowed (`style-src-attr`), not style elements: plotters measures each
/// chart label in a `<span style="font-…">`, and without it the labels are measured in the
/// wrong font.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; style-src-attr 'unsafe-inline'; img-src 'self' data:; connect-src 'self'; worker-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'; frame-ancestors 'self'";

/// Maps a request path to a file under `dir`, refusing `..`, absolute components and
/// dotfiles (`.git`, `.env`: nothing the page has); `.` components are dropped. The path is
/// percent-decoded first (a folder or file with a space in its name is `%20` in the address),
/// and the names are checked after the decoding, so that `%2e%2e` is `..` and refused.
pub fn resolve(dir: &Path, request_path: &str) -> Option<PathBuf> {
    let raw = request_path.split(['?', '#']).next().unwrap_or("/");
    let clean = percent_decoded(raw)?;
    let clean = clean.as_str();
    let rel: PathBuf = relative(clean)?;
    // A folder's address (ending in '/') is its index.html, as on any static host.
    Some(if clean.ends_with('/') {
        dir.join(rel).join("index.html")
    } else {
        dir.join(rel)
    })
}

/// The path with each `%XX` replaced by its byte, or `None` when an escape is not two hex
/// digits, the bytes are not UTF-8, or a decoded byte would change how the path splits into
/// names (`%2F` and `%5C`, a separator inside a name) or end a C string (`%00`).
fn percent_decoded(path: &str) -> Option<String> {
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3)?;
            // Two hex digits exactly (`from_str_radix` would take "+1").
            if !hex.iter().all(u8::is_ascii_hexdigit) {
                return None;
            }
            let b = u8::from_str_radix(std::str::from_utf8(hex).ok()?, 16).ok()?;
            if matches!(b, b'/' | b'\\' | 0) {
                return None;
            }
            out.push(b);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The request path's names, in order: `.` dropped, `..`, a root or prefix inside it and any
/// name starting with '.' refused.
fn relative(clean: &str) -> Option<PathBuf> {
    let mut rel = PathBuf::new();
    for c in Path::new(clean.trim_start_matches('/')).components() {
        match c {
            Component::CurDir => {}
            Component::Normal(name) if !name.to_string_lossy().starts_with('.') => rel.push(name),
            _ => return None,
        }
    }
    Some(rel)
}

/// What the server bounds: it serves one page to one machine, and nothing a client sends can
/// make it hold more than this.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Longest request head read (the request line and headers); longer is refused with 431.
    pub max_request_bytes: u64,
    /// How long a write may block.
    pub write_timeout: Duration,
    /// How long the whole request head may take to arrive, from the connection's first moment.
    pub head_deadline: Duration,
    /// Connections served at once; more are refused with 503 at once, without a thread.
    pub max_connections: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_request_bytes: 8 * 1024,
            write_timeout: Duration::from_secs(10),
            head_deadline: Duration::from_secs(5),
            max_connections: 64,
        }
    }
}

/// Whether a resolved path is outside `root`, or a dotfile or inside a dot-folder there (a
/// symlink inside the folder to its `.env` or `.git` is one: it served the dotfile, and a
/// folder's redirect showed that the dot-folder exists).
fn hidden(real: &Path, root: &Path) -> bool {
    real.strip_prefix(root).map_or(true, |rel| {
        rel.components()
            .any(|c| c.as_os_str().to_string_lossy().starts_with('.'))
    })
}

/// The file for a request, if it lies inside `dir` once every symlink is resolved.
fn file_inside(dir: &Path, request_path: &str) -> Option<PathBuf> {
    let f = resolve(dir, request_path)?;
    let real = f.canonicalize().ok()?;
    let root = dir.canonicalize().ok()?;
    (!hidden(&real, &root) && real.is_file()).then_some(real)
}

/// The `Cache-Control` header for a file: content-hashed names never change, so a browser may
/// keep them for a year; the page and the service worker are checked on every visit.
pub fn cache_control(name: &str) -> &'static str {
    if dist::is_hashed(name) {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    }
}

/// A response's headers beyond the status line and the body's length.
struct Head<'a> {
    kind: &'a str,
    cache: &'a str,
    encoding: Option<&'a str>,
}

const PLAIN: Head<'static> = Head {
    kind: "text/plain",
    cache: "no-cache",
    encoding: None,
};

/// Whether a request without a trailing '/' names a folder inside `dir`.
fn is_folder(dir: &Path, request_path: &str) -> bool {
    let clean = request_path.split(['?', '#']).next().unwrap_or("/");
    !clean.ends_with('/')
        && resolve(dir, clean).is_some_and(|f| {
            f.canonicalize()
                .ok()
                .zip(dir.canonicalize().ok())
                .is_some_and(|(real, root)| !hidden(&real, &root) && real.is_dir())
        })
}

fn write_response(stream: &mut TcpStream, status: &str, h: &Head, body: &[u8], head_only: bool) {
    write_response_idle(
        stream,
        status,
        h,
        body,
        head_only,
        Duration::from_secs(10),
        &|_| {},
    );
}

/// How long a write may block before its connection counts as idle (see [`Waiting`]).
const STALL: Duration = Duration::from_secs(1);

/// [`write_response`], telling `idle` when the client stops taking the answer (a piece of it
/// waited [`STALL`]) and when it takes it again (at least 16 KiB a second); given up after
/// `give_up` without that.
fn write_response_idle(
    stream: &mut TcpStream,
    status: &str,
    h: &Head,
    body: &[u8],
    head_only: bool,
    give_up: Duration,
    idle: &dyn Fn(bool),
) {
    let encoding = h
        .encoding
        .map(|e| format!("Content-Encoding: {e}\r\nVary: Accept-Encoding\r\n"))
        .unwrap_or_default();
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: {}\r\n{encoding}X-Content-Type-Options: nosniff\r\nContent-Security-Policy: {CONTENT_SECURITY_POLICY}\r\nConnection: close\r\n\r\n",
        h.kind,
        body.len(),
        h.cache,
    );
    // The head, then the body as it is (not copied behind the head: a file's bytes are in
    // memory once per connection).
    let parts: [&[u8]; 2] = [head.as_bytes(), if head_only { &[] } else { body }];
    // In pieces of CHUNK, so that a call returns as soon as the client has taken one: a call
    // that waits STALL (with part of a piece sent or none) is a client not taking the answer.
    const CHUNK: usize = 16 << 10;
    let _ = stream.set_write_timeout(Some(STALL));
    let (mut moved, mut stalled) = (std::time::Instant::now(), false);
    for part in parts {
        let mut done = 0;
        while done < part.len() {
            let t0 = std::time::Instant::now();
            let end = part.len().min(done + CHUNK);
            match stream.write(&part[done..end]) {
                Ok(0) | Err(_) if t0.elapsed() < STALL => return, // gone
                Ok(n) => done += n,
                Err(_) => {}
            }
            if t0.elapsed() < STALL {
                moved = std::time::Instant::now();
                if stalled {
                    stalled = false;
                    idle(false);
                }
            } else if moved.elapsed() >= give_up {
                return;
            } else if !stalled {
                stalled = true;
                idle(true);
            }
        }
    }
}

/// A request head: its first line and the encodings the client accepts.
struct Request {
    line: String,
    accept_encoding: String,
}

/// A stream read against one deadline: each read may wait only for what is left of it.
struct Deadline<'a> {
    stream: &'a TcpStream,
    until: std::time::Instant,
}

impl Read for Deadline<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let left = self
            .until
            .saturating_duration_since(std::time::Instant::now());
        if left.is_zero() {
            return Err(std::io::ErrorKind::TimedOut.into());
        }
        self.stream.set_read_timeout(Some(left))?;
        self.stream.read(buf)
    }
}

/// Reads the request head, at most `limit` bytes, all of it before `until`; `None` if it is
/// longer or incomplete, an error if the deadline passes.
fn read_head(
    stream: &TcpStream,
    limit: u64,
    until: std::time::Instant,
) -> Result<Option<Request>, std::io::Error> {
    let mut reader = BufReader::new(Deadline { stream, until }.take(limit));
    let mut line = String::new();
    if text_line(&mut reader, &mut line)? == 0 || !line.ends_with('\n') {
        return Ok(None);
    }
    // Headers, within the same budget, up to the empty line: only Accept-Encoding is kept.
    let mut accept_encoding = String::new();
    let mut header = String::new();
    loop {
        header.clear();
        if text_line(&mut reader, &mut header)? == 0 || !header.ends_with('\n') {
            return Ok(None);
        }
        if header.trim().is_empty() {
            return Ok(Some(Request {
                line,
                accept_encoding,
            }));
        }
        if let Some((k, v)) = header.split_once(':') {
            if k.trim().eq_ignore_ascii_case("accept-encoding") {
                accept_encoding = v.trim().to_ascii_lowercase();
            }
        }
    }
}

/// One line of the head as text, bytes that are not UTF-8 replaced (a `Referer` with a Latin-1
/// byte once ended the connection without an answer).
fn text_line(reader: &mut impl BufRead, line: &mut String) -> std::io::Result<usize> {
    let mut bytes = Vec::new();
    let n = reader.read_until(b'\n', &mut bytes)?;
    line.push_str(&String::from_utf8_lossy(&bytes));
    Ok(n)
}

/// Whether an `Accept-Encoding` value admits `coding` (a `q=0` refuses it).
fn accepts(accept_encoding: &str, coding: &str) -> bool {
    accept_encoding.split(',').any(|item| {
        let mut parts = item.split(';');
        parts.next().is_some_and(|c| c.trim() == coding)
            && !parts.any(|p| {
                p.trim()
                    .strip_prefix("q=")
                    .and_then(|q| q.trim().parse::<f64>().ok())
                    .is_some_and(|q| q == 0.0)
            })
    })
}

/// The bytes to send for `file` and their encoding: the precompressed `.br` or `.gz` beside
/// it when the client accepts that coding, else the file itself.
fn body_for(
    file: &Path,
    accept_encoding: &str,
) -> std::io::Result<(Vec<u8>, Option<&'static str>)> {
    for (coding, ext) in [("br", "br"), ("gzip", "gz")] {
        if accepts(accept_encoding, coding) {
            let mut name = file.as_os_str().to_owned();
            name.push(".");
            name.push(ext);
            let pre = PathBuf::from(name);
            // The compressed twin must lie beside the file itself, not behind a symlink.
            if pre.is_file() && !pre.is_symlink() {
                return Ok((std::fs::read(pre)?, Some(coding)));
            }
        }
    }
    Ok((std::fs::read(file)?, None))
}

/// Closes gently after refusing a request that was not read whole: stops writing, then reads
/// and drops what is still arriving (at most 1 MiB, through a fixed 8 KiB buffer), so the
/// client reads the answer instead of a connection reset.
fn linger(stream: &mut TcpStream) {
    let _ = stream.shutdown(std::net::Shutdown::Write);
    // At most 1 s in all, not per read: a client trickling bytes after a refusal must not
    // hold the connection (a second reliability review held one this way for good).
    let mut rest = Deadline {
        stream,
        until: std::time::Instant::now() + Duration::from_secs(1),
    };
    let mut buf = [0u8; 8192];
    let mut left: usize = 1 << 20;
    while left > 0 {
        match rest.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(n) => left = left.saturating_sub(n),
        }
    }
}

/// A folder asked for without its '/': the browser is sent to the folder, so relative names
/// work. The address is rebuilt from its names (`//host` would be another site's); the query
/// is kept, so that a shared link to the folder without its '/' still sets the lab up.
fn redirect_to_folder(stream: &mut TcpStream, path: &str) {
    let clean = path.split(['?', '#']).next().unwrap_or(path);
    // The names as the request wrote them (still percent-encoded, as a Location must be),
    // without the empty and `.` ones (`%2e` among them).
    let names: Vec<&str> = clean
        .split('/')
        .filter(|n| !n.is_empty() && percent_decoded(n).is_some_and(|d| d != "."))
        .collect();
    let query = path
        .split_once('?')
        .map(|(_, q)| format!("?{}", q.split('#').next().unwrap_or("")))
        .unwrap_or_default();
    // The root's names are none: `/.` is sent to `/`, not to `//` (an address with no host).
    let to = if names.is_empty() {
        format!("/{query}")
    } else {
        format!("/{}/{query}", names.join("/"))
    };
    let _ = write!(
        stream,
        "HTTP/1.1 301 Moved Permanently\r\nLocation: {to}\r\nContent-Length: 0\r\nX-Content-Type-Options: nosniff\r\nContent-Security-Policy: {CONTENT_SECURITY_POLICY}\r\nConnection: close\r\n\r\n"
    );
}

/// Answers one request. `idle(true)` says the connection is moving no data (its head not yet
/// read, a refusal's linger, a client that stopped taking the answer), `idle(false)` that it
/// is again; it starts idle.
fn respond(mut stream: TcpStream, dir: &Path, limits: Limits, idle: &dyn Fn(bool)) {
    let until = std::time::Instant::now() + limits.head_deadline;
    let req = match read_head(&stream, limits.max_request_bytes, until) {
        Ok(Some(req)) => req,
        Ok(None) => {
            // Refused, then lingering: still idle, so it is let go under pressure (96
            // clients each sending a head too long and reopening held the server through
            // their linger).
            let msg = b"request head too large or incomplete";
            write_response(
                &mut stream,
                "431 Request Header Fields Too Large",
                &PLAIN,
                msg,
                false,
            );
            linger(&mut stream);
            return;
        }
        Err(_) => return, // not whole by the deadline, or gone
    };
    idle(false);
    let mut parts = req.line.split_whitespace();
    let (method, path) = (parts.next().unwrap_or(""), parts.next().unwrap_or("/"));
    let head_only = method == "HEAD";
    let mut answer = |status: &str, h: &Head, body: &[u8]| {
        write_response_idle(
            &mut stream,
            status,
            h,
            body,
            head_only,
            limits.write_timeout,
            idle,
        );
    };
    match (method, file_inside(dir, path)) {
        ("GET" | "HEAD", Some(f)) => match body_for(&f, &req.accept_encoding) {
            Ok((b, encoding)) => {
                let name = f.file_name().and_then(|n| n.to_str()).unwrap_or("");
                let h = Head {
                    kind: mime(&f),
                    cache: cache_control(name),
                    encoding,
                };
                answer("200 OK", &h, &b);
            }
            Err(_) => answer("500 Internal Server Error", &PLAIN, b"read error"),
        },
        ("GET" | "HEAD", None) if is_folder(dir, path) => redirect_to_folder(&mut stream, path),
        ("GET" | "HEAD", None) => answer("404 Not Found", &PLAIN, b"not found"),
        _ => answer("405 Method Not Allowed", &PLAIN, b""),
    }
}

/// The open connections, and those of them moving no data, longest idle first: when every
/// connection is taken, the one idle longest is let go for the new one. A connection is idle
/// until its request head has been read, while it lingers after a refusal, and while its
/// client takes none of the answer (a write blocked for [`STALL`]). Clients that opened
/// connections and sent nothing, reopening each as the head's deadline cut it (13 a second),
/// held all 64, and so did clients that sent a head too long and reopened after each linger,
/// or asked for a large file and never read it; every other client was answered 503. A
/// browser's head arrives and its answer is taken within milliseconds, so it is never the
/// longest idle for long.
#[derive(Default)]
struct Waiting {
    next_id: u64,
    handles: std::collections::HashMap<u64, TcpStream>,
    idle: std::collections::VecDeque<u64>,
}

impl Waiting {
    /// Registers a connection, idle (a handle to it, to close it by); its id, or `None` when
    /// no handle could be made (it is then never let go early).
    fn add(&mut self, stream: &TcpStream) -> Option<u64> {
        let handle = stream.try_clone().ok()?;
        self.next_id += 1;
        self.handles.insert(self.next_id, handle);
        self.idle.push_back(self.next_id);
        Some(self.next_id)
    }

    /// Marks a connection idle (at the back: idle the shortest) or moving.
    fn set_idle(&mut self, id: Option<u64>, idle: bool) {
        let Some(id) = id else { return };
        self.idle.retain(|&i| i != id);
        if idle && self.handles.contains_key(&id) {
            self.idle.push_back(id);
        }
    }

    fn remove(&mut self, id: Option<u64>) {
        self.set_idle(id, false);
        if let Some(id) = id {
            self.handles.remove(&id);
        }
    }

    /// Closes the connection idle longest; false when none is idle.
    fn let_go_oldest(&mut self) -> bool {
        let Some(id) = self.idle.pop_front() else {
            return false;
        };
        if let Some(s) = self.handles.remove(&id) {
            let _ = s.shutdown(std::net::Shutdown::Both);
        }
        true
    }
}

/// The waiting list, whatever a thread that panicked holding it left (a list of handles
/// stays a list).
fn lock(w: &std::sync::Mutex<Waiting>) -> std::sync::MutexGuard<'_, Waiting> {
    w.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Serves `dir` on `listener` until the process ends, within `limits`.
pub fn run_server(listener: TcpListener, dir: PathBuf, limits: Limits) {
    let active = Arc::new(AtomicUsize::new(0));
    let waiting = Arc::new(std::sync::Mutex::new(Waiting::default()));
    for mut stream in listener.incoming().flatten() {
        if active.load(Ordering::SeqCst) >= limits.max_connections
            && !lock(&waiting).let_go_oldest()
        {
            write_response(
                &mut stream,
                "503 Service Unavailable",
                &PLAIN,
                b"too many connections",
                false,
            );
            continue;
        }
        active.fetch_add(1, Ordering::SeqCst);
        let id = lock(&waiting).add(&stream);
        let (dir, active, waiting) = (dir.clone(), Arc::clone(&active), Arc::clone(&waiting));
        std::thread::spawn(move || {
            respond(stream, &dir, limits, &|idle| {
                lock(&waiting).set_idle(id, idle)
            });
            lock(&waiting).remove(id);
            active.fetch_sub(1, Ordering::SeqCst);
        });
    }
}

/// `cargo xtask serve [--port N] [--no-build] [--dir DIR]`: builds `dist/` and serves it
/// (`--no-build` serves the `dist/` there is; `--dir` serves another folder, as is).
pub fn serve(args: &[String]) -> Result<(), String> {
    let mut port: u16 = 8000;
    let mut build = true;
    let mut dir = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--port" => {
                port = it
                    .next()
                    .and_then(|p| p.parse().ok())
                    .filter(|p| *p > 0)
                    .ok_or("--port needs a port number in [1, 65535]")?
            }
            "--no-build" => build = false,
            "--dir" => dir = Some(PathBuf::from(it.next().ok_or("--dir needs a folder")?)),
            other => {
                return Err(format!(
                    "serve: unknown flag '{other}'; valid: --port N, --no-build, --dir DIR"
                ))
            }
        }
    }
    let dir = match dir {
        Some(d) if d.is_dir() => d,
        Some(d) => return Err(format!("serve: --dir {} is not a folder", d.display())),
        None => {
            if build {
                install::web_tools()?;
                build_web()?;
                dist::dist(&["--no-build".to_owned()])?;
            }
            let dist = root().join("dist");
            if !dist.join("index.html").is_file() {
                return Err(
                    "serve: dist/ has no index.html; run `cargo xtask dist` (or serve without --no-build)"
                        .into(),
                );
            }
            dist
        }
    };
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    println!("Power Assist Lab: http://127.0.0.1:{port}/");
    run_server(listener, dir, Limits::default());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_cannot_escape_the_web_folder() {
        let d = Path::new("/srv/web");
        assert_eq!(resolve(d, "/"), Some(d.join("index.html")));
        assert_eq!(resolve(d, "/pkg/a.wasm?x=1"), Some(d.join("pkg/a.wasm")));
        assert_eq!(
            resolve(d, "/course/lab/?alpha=1"),
            Some(d.join("course/lab/index.html"))
        );
        assert_eq!(resolve(d, "/../etc/passwd"), None);
        assert_eq!(mime(Path::new("x.wasm")), "application/wasm");
    }

    /// The defect: the path was not percent-decoded, so a file or folder with a space in its
    /// name (`%20` in every browser's request) answered 404. The names are checked after the
    /// decoding: an encoded `..`, dotfile or separator stays refused.
    #[test]
    fn paths_are_percent_decoded_before_they_are_checked() {
        let d = Path::new("/srv/web");
        assert_eq!(
            resolve(d, "/physics%20lab/index%2Ehtml"),
            Some(d.join("physics lab/index.html"))
        );
        assert_eq!(resolve(d, "/caf%C3%A9/"), Some(d.join("café/index.html")));
        for refused in [
            "/%2e%2e/etc/passwd",
            "/sub/%2E%2E/%2E%2E/x",
            "/%2eenv",
            "/a%2Fb",
            "/a%5Cb",
            "/a%00b",
            "/a%zzb",
            "/a%2",
            "/a%+1",
            "/%ff",
        ] {
            assert_eq!(resolve(d, refused), None, "{refused}");
        }
    }

    /// A server on an ephemeral loopback port over a fresh folder with `index.html`, and a
    /// symlink in it to a file outside.
    fn server(limits: Limits) -> (std::net::SocketAddr, PathBuf) {
        let base = std::env::temp_dir().join(format!(
            "xtask-serve-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let web = base.join("web");
        std::fs::create_dir_all(&web).unwrap();
        std::fs::write(web.join("index.html"), "<p>hi</p>").unwrap();
        std::fs::write(base.join("secret.txt"), "secret").unwrap();
        let _ = std::fs::remove_file(web.join("link.txt"));
        std::os::unix::fs::symlink(base.join("secret.txt"), web.join("link.txt")).unwrap();
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let addr = listener.local_addr().unwrap();
        std::thread::spawn(move || run_server(listener, web, limits));
        (addr, base)
    }

    fn request(addr: std::net::SocketAddr, raw: &[u8]) -> String {
        let mut s = TcpStream::connect(addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
        let _ = s.write_all(raw);
        let mut out = Vec::new();
        let _ = s.read_to_end(&mut out);
        String::from_utf8_lossy(&out).into_owned()
    }

    #[test]
    fn serves_the_page_with_nosniff_and_nothing_outside_web() {
        let (addr, base) = server(Limits::default());
        let ok = request(addr, b"GET / HTTP/1.1\r\nHost: x\r\n\r\n");
        assert!(ok.starts_with("HTTP/1.1 200 OK"), "{ok}");
        assert!(ok.contains("X-Content-Type-Options: nosniff"));
        let link = request(addr, b"GET /link.txt HTTP/1.1\r\n\r\n");
        assert!(
            link.starts_with("HTTP/1.1 404"),
            "a symlink out of web/ is served: {link}"
        );
        assert!(!link.contains("secret"));
        let _ = std::fs::remove_dir_all(base);
    }

    #[test]
    fn the_precompressed_twin_and_the_cache_headers_follow_the_name() {
        let (addr, base) = server(Limits::default());
        let web = base.join("web");
        std::fs::write(web.join("app.0123456789abcdef.js"), "raw").unwrap();
        std::fs::write(web.join("app.0123456789abcdef.js.br"), "BR").unwrap();
        std::fs::create_dir_all(web.join("course")).unwrap();
        std::fs::write(web.join("course/index.html"), "<p>lab</p>").unwrap();
        let get = |extra: &str| {
            request(
                addr,
                format!("GET /app.0123456789abcdef.js HTTP/1.1\r\n{extra}\r\n").as_bytes(),
            )
        };
        let br = get("Accept-Encoding: gzip, br\r\n");
        assert!(
            br.contains("Content-Encoding: br") && br.ends_with("BR"),
            "{br}"
        );
        assert!(br.contains("immutable"), "{br}");
        let raw = get("");
        assert!(
            !raw.contains("Content-Encoding") && raw.ends_with("raw"),
            "{raw}"
        );
        let refused = get("Accept-Encoding: br;q=0, gzip\r\n");
        assert!(
            refused.ends_with("raw"),
            "no .gz twin, br refused: {refused}"
        );
        let page = request(addr, b"GET / HTTP/1.1\r\n\r\n");
        assert!(page.contains("Cache-Control: no-cache"), "{page}");
        let folder = request(addr, b"GET /course HTTP/1.1\r\n\r\n");
        assert!(
            folder.starts_with("HTTP/1.1 301") && folder.contains("Location: /course/"),
            "{folder}"
        );
        assert!(request(addr, b"GET /course/ HTTP/1.1\r\n\r\n").ends_with("<p>lab</p>"));
        let _ = std::fs::remove_dir_all(base);
    }

    #[test]
    fn a_huge_request_line_is_refused_after_the_limit() {
        let (addr, base) = server(Limits::default());
        let mut raw = b"GET /".to_vec();
        raw.extend(std::iter::repeat_n(b'a', 256 << 10));
        let r = request(addr, &raw);
        assert!(r.starts_with("HTTP/1.1 431"), "{}", &r[..r.len().min(80)]);
        let _ = std::fs::remove_dir_all(base);
    }

    #[test]
    fn a_silent_connection_is_closed_after_the_timeout() {
        let limits = Limits {
            head_deadline: Duration::from_millis(200),
            ..Limits::default()
        };
        let (addr, base) = server(limits);
        let mut s = TcpStream::connect(addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
        let t0 = std::time::Instant::now();
        let mut buf = [0u8; 64];
        // The server closes without an answer: read returns 0 (or a reset), well before 5 s.
        let n = s.read(&mut buf).unwrap_or(0);
        assert_eq!(n, 0);
        assert!(t0.elapsed() < Duration::from_secs(3), "{:?}", t0.elapsed());
        let _ = std::fs::remove_dir_all(base);
    }

    /// The defects: clients that opened connections and sent nothing (reopening each as it
    /// was cut), sent a head too long (reopening after each linger), or asked for a large
    /// file and never read it, held every connection, and every other client was answered
    /// 503. At the cap the connection idle longest is let go for a new one; one whose client
    /// is taking its answer never is, and beyond those the new one is refused.
    #[test]
    fn at_the_cap_an_idle_connection_is_let_go_and_a_moving_one_is_not() {
        let limits = Limits {
            max_connections: 3,
            head_deadline: Duration::from_secs(5),
            ..Limits::default()
        };
        let (addr, base) = server(limits);
        std::fs::write(base.join("web/big.bin"), vec![7u8; 32 << 20]).unwrap();
        let ok = |what: &str| {
            let r = request(addr, b"GET / HTTP/1.1\r\n\r\n");
            assert!(r.starts_with("HTTP/1.1 200"), "{what}: {r}");
        };
        // Silent: the oldest is closed, its read ends at once.
        let mut silent: Vec<TcpStream> =
            (0..3).map(|_| TcpStream::connect(addr).unwrap()).collect();
        std::thread::sleep(Duration::from_millis(200));
        ok("three silent connections");
        silent[0]
            .set_read_timeout(Some(Duration::from_secs(2)))
            .unwrap();
        assert_eq!(silent[0].read(&mut [0u8; 8]).unwrap_or(0), 0);
        drop(silent);
        std::thread::sleep(Duration::from_millis(200));
        // Lingering after a head too long.
        let long: Vec<TcpStream> = (0..3)
            .map(|_| {
                let mut s = TcpStream::connect(addr).unwrap();
                let _ = s.write_all(&[b'a'; 9000]);
                s
            })
            .collect();
        std::thread::sleep(Duration::from_millis(300));
        ok("three lingering connections");
        drop(long);
        std::thread::sleep(Duration::from_millis(1200));
        // Asking for 32 MB and reading none of it: idle once a write has blocked STALL (the
        // write that filled the buffers returns what it wrote after STALL, the next one
        // nothing after another).
        let unread: Vec<TcpStream> = (0..3).map(|_| get_big(addr)).collect();
        std::thread::sleep(2 * STALL + Duration::from_millis(700));
        ok("three clients that read nothing");
        drop(unread);
        let _ = std::fs::remove_dir_all(base);
    }

    /// A connection whose client takes its answer is never let go: with one allowed and a
    /// client reading a large file steadily, a new one is refused.
    #[test]
    fn a_connection_taking_its_answer_is_not_let_go() {
        let limits = Limits {
            max_connections: 1,
            ..Limits::default()
        };
        let (addr, base) = server(limits);
        std::fs::write(base.join("web/big.bin"), vec![7u8; 64 << 20]).unwrap();
        let mut reader = get_big(addr);
        let stop = Arc::new(std::sync::atomic::AtomicBool::new(false));
        let stopped = Arc::clone(&stop);
        let t = std::thread::spawn(move || {
            let mut buf = vec![0u8; 64 << 10];
            while !stopped.load(Ordering::SeqCst) && reader.read(&mut buf).is_ok_and(|n| n > 0) {
                std::thread::sleep(Duration::from_millis(20));
            }
        });
        std::thread::sleep(STALL + Duration::from_millis(500));
        let r = request(addr, b"GET / HTTP/1.1\r\n\r\n");
        assert!(r.starts_with("HTTP/1.1 503"), "{r}");
        stop.store(true, Ordering::SeqCst);
        let _ = t.join();
        let _ = std::fs::remove_dir_all(base);
    }

    /// A request for the 32 MB file, whose answer is not read.
    fn get_big(addr: std::net::SocketAddr) -> TcpStream {
        let mut s = TcpStream::connect(addr).unwrap();
        s.write_all(b"GET /big.bin HTTP/1.1\r\n\r\n").unwrap();
        s
    }

    /// The defect: the 10 s timeout counted per read, so 64 clients sending a byte every 5 s
    /// held every connection for as long as they liked. Now the whole head has a deadline: a
    /// client trickling a byte every 100 ms (each read well inside any per-read timeout) is
    /// cut off at the deadline.
    #[test]
    fn a_trickling_client_is_cut_off_at_the_heads_deadline() {
        let limits = Limits {
            head_deadline: Duration::from_millis(500),
            ..Limits::default()
        };
        let (addr, base) = server(limits);
        let mut s = TcpStream::connect(addr).unwrap();
        let t0 = std::time::Instant::now();
        let mut cut = None;
        for b in b"GET /index.html HTTP/1.1\r\nHost: x"
            .iter()
            .cycle()
            .take(60)
        {
            std::thread::sleep(Duration::from_millis(100));
            if s.write_all(&[*b]).is_err() {
                cut = Some(t0.elapsed());
                break;
            }
            let mut probe = [0u8; 1];
            s.set_read_timeout(Some(Duration::from_millis(1))).unwrap();
            if matches!(s.read(&mut probe), Ok(0)) {
                cut = Some(t0.elapsed());
                break;
            }
        }
        let cut = cut.expect("the server kept the trickling connection for 6 s");
        assert!(cut < Duration::from_secs(2), "{cut:?}");
        let _ = std::fs::remove_dir_all(base);
    }

    /// `//sub` named the folder `sub` and was answered `Location: //sub/`, which a browser
    /// reads as the host `sub`. Dotfiles were served, and `/./index.html` answered 404.
    #[test]
    fn redirects_stay_on_this_host_dotfiles_are_hidden_and_dots_are_dropped() {
        let (addr, base) = server(Limits::default());
        let web = base.join("web");
        std::fs::create_dir_all(web.join("sub")).unwrap();
        std::fs::write(web.join("sub/index.html"), "<p>sub</p>").unwrap();
        std::fs::write(web.join(".env"), "SECRET=1").unwrap();
        let r = request(addr, b"GET //sub HTTP/1.1\r\n\r\n");
        assert!(
            r.starts_with("HTTP/1.1 301") && r.contains("Location: /sub/\r\n"),
            "{r}"
        );
        for (path, to) in [
            ("/.", "/"),
            ("/.?x=1", "/?x=1"),
            ("/%2e", "/"),
            ("/sub/%2e", "/sub/"),
        ] {
            let r = request(addr, format!("GET {path} HTTP/1.1\r\n\r\n").as_bytes());
            assert!(r.contains(&format!("Location: {to}\r\n")), "{path}: {r}");
        }
        let r = request(addr, b"GET /sub//./ HTTP/1.1\r\n\r\n");
        assert!(r.ends_with("<p>sub</p>"), "{r}");
        let r = request(addr, b"GET /./index.html HTTP/1.1\r\n\r\n");
        assert!(
            r.starts_with("HTTP/1.1 200") && r.ends_with("<p>hi</p>"),
            "{r}"
        );
        // A symlink inside the folder to its dotfile is a dotfile too.
        std::os::unix::fs::symlink(web.join(".env"), web.join("envlink")).unwrap();
        std::fs::create_dir_all(web.join(".hid")).unwrap();
        std::os::unix::fs::symlink(web.join(".hid"), web.join("hidlink")).unwrap();
        for path in ["/.env", "/sub/../.env", "/./.env", "/envlink", "/hidlink"] {
            let r = request(addr, format!("GET {path} HTTP/1.1\r\n\r\n").as_bytes());
            assert!(r.starts_with("HTTP/1.1 404"), "{path}: {r}");
        }
        let _ = std::fs::remove_dir_all(base);
    }

    #[test]
    fn every_answer_carries_the_pages_content_security_policy() {
        let (addr, base) = server(Limits::default());
        for raw in [
            &b"GET / HTTP/1.1\r\n\r\n"[..],
            b"GET /nothing HTTP/1.1\r\n\r\n",
        ] {
            let r = request(addr, raw);
            assert!(
                r.contains(&format!(
                    "Content-Security-Policy: {CONTENT_SECURITY_POLICY}\r\n"
                )),
                "{r}"
            );
        }
        // The page's own meta says the same, less what only a header can say.
        let html = std::fs::read_to_string(root().join("web/index.html")).unwrap();
        let meta = CONTENT_SECURITY_POLICY.replace("; frame-ancestors 'self'", "");
        assert!(
            html.contains(&format!(
                "http-equiv=\"Content-Security-Policy\" content=\"{meta}\""
            )),
            "web/index.html's CSP meta differs from serve.rs's"
        );
        let _ = std::fs::remove_dir_all(base);
    }

    /// From the second reliability review: after a 431 the rest of the request was read a
    /// second at a time with no end (a trickling client held the connection for good); a
    /// folder's redirect dropped the query and the headers; a non-UTF-8 byte in a header ended
    /// the connection without an answer.
    #[test]
    fn a_refusal_lingers_a_second_and_redirects_keep_the_query_and_headers() {
        let (addr, base) = server(Limits::default());
        std::fs::create_dir_all(base.join("web/sub")).unwrap();
        std::fs::write(base.join("web/sub/index.html"), "<p>sub</p>").unwrap();
        let mut s = TcpStream::connect(addr).unwrap();
        let mut raw = b"GET /".to_vec();
        raw.extend(std::iter::repeat_n(b'a', 9000));
        s.write_all(&raw).unwrap();
        let t0 = std::time::Instant::now();
        let mut closed = false;
        for _ in 0..40 {
            std::thread::sleep(Duration::from_millis(100));
            if s.write_all(b"a").is_err() {
                closed = true;
                break;
            }
            s.set_read_timeout(Some(Duration::from_millis(1))).unwrap();
            let mut buf = [0u8; 4096];
            loop {
                match s.read(&mut buf) {
                    Ok(0) => {
                        closed = true;
                        break;
                    }
                    Ok(_) => continue,
                    Err(_) => break,
                }
            }
            if closed {
                break;
            }
        }
        assert!(
            closed && t0.elapsed() < Duration::from_secs(3),
            "{:?}",
            t0.elapsed()
        );
        let r = request(addr, b"GET /sub?alpha=0.5 HTTP/1.1\r\n\r\n");
        assert!(r.contains("Location: /sub/?alpha=0.5\r\n"), "{r}");
        assert!(
            r.contains("X-Content-Type-Options: nosniff")
                && r.contains("Content-Security-Policy: "),
            "{r}"
        );
        let r = request(addr, b"GET / HTTP/1.1\r\nReferer: caf\xe9\r\n\r\n");
        assert!(r.starts_with("HTTP/1.1 200"), "{r}");
        let _ = std::fs::remove_dir_all(base);
    }
}
