//! A small static file server for `web/`, bound to 127.0.0.1 only, with the MIME types the
//! page needs (`.wasm` as `application/wasm`, `.js` as a module script).

use std::io::{BufRead, BufReader, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};

use crate::{build_web, install, root};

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

/// Maps a request path to a file under `dir`, refusing `..` and absolute components.
pub fn resolve(dir: &Path, request_path: &str) -> Option<PathBuf> {
    let clean = request_path.split(['?', '#']).next().unwrap_or("/");
    let rel = clean.trim_start_matches('/');
    let rel = if rel.is_empty() { "index.html" } else { rel };
    let rel = Path::new(rel);
    if rel.components().any(|c| !matches!(c, Component::Normal(_))) {
        return None;
    }
    Some(dir.join(rel))
}

fn respond(mut stream: TcpStream, dir: &Path) {
    let mut line = String::new();
    if BufReader::new(&stream).read_line(&mut line).is_err() {
        return;
    }
    let mut parts = line.split_whitespace();
    let (method, path) = (parts.next().unwrap_or(""), parts.next().unwrap_or("/"));
    let file = resolve(dir, path).filter(|p| p.is_file());
    let (status, body, kind) = match (method, file) {
        ("GET" | "HEAD", Some(f)) => match std::fs::read(&f) {
            Ok(b) => ("200 OK", b, mime(&f)),
            Err(_) => (
                "500 Internal Server Error",
                b"read error".to_vec(),
                "text/plain",
            ),
        },
        ("GET" | "HEAD", None) => ("404 Not Found", b"not found".to_vec(), "text/plain"),
        _ => ("405 Method Not Allowed", Vec::new(), "text/plain"),
    };
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = stream.write_all(head.as_bytes());
    if method != "HEAD" {
        let _ = stream.write_all(&body);
    }
}

/// `cargo xtask serve [--port N] [--no-build]`.
pub fn serve(args: &[String]) -> Result<(), String> {
    let mut port: u16 = 8000;
    let mut build = true;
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
            other => {
                return Err(format!(
                    "serve: unknown flag '{other}'; valid: --port N, --no-build"
                ))
            }
        }
    }
    if build {
        install::web_tools()?;
        build_web()?;
    }
    let dir = root().join("web");
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    println!("Power Assist Lab: http://127.0.0.1:{port}/");
    for stream in listener.incoming().flatten() {
        let dir = dir.clone();
        std::thread::spawn(move || respond(stream, &dir));
    }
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
        assert_eq!(resolve(d, "/../etc/passwd"), None);
        assert_eq!(mime(Path::new("x.wasm")), "application/wasm");
    }
}
