//! `cargo xtask serve`: the demo's folder over http://127.0.0.1, so a
//! browser can open the live page (WebGPU needs a secure context, and a
//! page from file:// may not fetch its own files; localhost is allowed
//! both). GET of plain files under the folder only; one request at a time.

use anyhow::Context as _;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct ServeArgs {
    /// The folder to serve
    #[arg(long, default_value = "target/ddgi/demo")]
    dir: PathBuf,
    /// The port on 127.0.0.1 (0: any free one)
    #[arg(long, default_value_t = 8000)]
    port: u16,
}

pub fn run(args: ServeArgs) -> anyhow::Result<()> {
    let dir = crate::util::root().join(&args.dir);
    anyhow::ensure!(
        dir.join("live/index.html").is_file(),
        "{} has no live/index.html: run `cargo xtask demo` first",
        dir.display()
    );
    let listener = TcpListener::bind(("127.0.0.1", args.port))
        .with_context(|| format!("listening on 127.0.0.1:{}", args.port))?;
    let port = listener.local_addr()?.port();
    println!(
        "serving {} at http://127.0.0.1:{port}/live/ (Ctrl-C stops)",
        dir.display()
    );
    for stream in listener.incoming().flatten() {
        if let Err(e) = answer(stream, &dir) {
            eprintln!("serve: {e}");
        }
    }
    Ok(())
}

/// The file a request path names under `dir`: no `..`, no absolute or
/// odd components; a folder gives its index.html.
fn file_for(dir: &Path, path: &str) -> Option<PathBuf> {
    let path = path.split(['?', '#']).next()?;
    let mut file = dir.to_path_buf();
    for part in Path::new(path.trim_start_matches('/')).components() {
        match part {
            Component::Normal(p) => file.push(p),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if file.is_dir() {
        file.push("index.html");
    }
    file.is_file().then_some(file)
}

fn content_type(file: &Path) -> &'static str {
    match file.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript",
        Some("json") => "application/json",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        Some("wgsl") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

fn answer(stream: TcpStream, dir: &Path) -> anyhow::Result<()> {
    let mut reader = BufReader::new(stream.try_clone()?).take(16 * 1024);
    let mut line = String::new();
    reader.read_line(&mut line)?;
    // The headers are read and dropped (up to the bound above): a socket
    // closed with a request still unread may reset the browser's side.
    let mut header = String::new();
    while reader.read_line(&mut header)? > 2 {
        header.clear();
    }
    let mut parts = line.split_whitespace();
    let (method, path) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let mut stream = stream;
    let found = (method == "GET").then(|| file_for(dir, path)).flatten();
    match found.map(|f| std::fs::read(&f).map(|b| (f, b))) {
        Some(Ok((file, body))) => {
            write!(
                stream,
                "HTTP/1.1 200 OK\r\ncontent-type: {}\r\ncontent-length: {}\r\ncache-control: no-store\r\nconnection: close\r\n\r\n",
                content_type(&file),
                body.len()
            )?;
            stream.write_all(&body)?;
        }
        _ => {
            let status = if method == "GET" {
                "404 Not Found"
            } else {
                "405 Method Not Allowed"
            };
            write!(
                stream,
                "HTTP/1.1 {status}\r\ncontent-length: 0\r\nconnection: close\r\n\r\n"
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_files_under_the_folder_are_served() {
        let dir = std::env::temp_dir().join(format!("ddgi-serve-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("live")).unwrap();
        std::fs::write(dir.join("live/index.html"), "x").unwrap();
        assert_eq!(file_for(&dir, "/live/"), Some(dir.join("live/index.html")));
        assert_eq!(
            file_for(&dir, "/live/index.html?check"),
            Some(dir.join("live/index.html"))
        );
        assert_eq!(file_for(&dir, "/live/../../etc/passwd"), None);
        assert_eq!(file_for(&dir, "/missing.js"), None);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
