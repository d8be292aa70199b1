//! The page's message catalogs, `web/i18n/<lang>.json` (one flat JSON object of strings per
//! language, English the reference), read by Rust:
//!
//! - [`parse`] and [`to_json`]: the std-only reader the build (`cargo xtask dist`) checks and
//!   writes each catalog with;
//! - [`tr`], [`trf()`] and [`trf!`]: the texts the wasm modules and the charts show, from the
//!   catalog the page handed over with [`set_catalog`] (the one of the language it shows).
//!   Natively (the command-line tool, the tests) the catalog is English, read from
//!   `web/i18n/en.json` at build time; in wasm nothing is built in, so that a page in Japanese
//!   does not also carry the English.
//!
//! A message's `{name}` placeholders are filled by [`trf()`] and [`trf!`]; numbers are
//! formatted by the caller, with the decimal point the paper uses in every language.

use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt::Display;
use std::rc::Rc;

/// A catalog: key → message, in the file's order.
pub type Catalog = Vec<(String, String)>;

/// Parses a flat JSON object whose values are all strings.
pub fn parse(text: &str, file: &str) -> Result<Catalog, String> {
    let mut p = Parser {
        s: text.as_bytes(),
        at: 0,
        file,
    };
    p.blank();
    p.expect(b'{')?;
    let mut out: Catalog = Vec::new();
    p.blank();
    if p.peek() == Some(b'}') {
        p.at += 1;
    } else {
        loop {
            p.blank();
            let key = p.string()?;
            p.blank();
            p.expect(b':')?;
            p.blank();
            let value = p.string()?;
            if out.iter().any(|(k, _)| *k == key) {
                return Err(format!("{file}: the key \"{key}\" is there twice"));
            }
            out.push((key, value));
            p.blank();
            match p.next() {
                Some(b',') => {}
                Some(b'}') => break,
                _ => return Err(p.error("',' or '}'")),
            }
        }
    }
    p.blank();
    if p.at != p.s.len() {
        return Err(p.error("the end of the file"));
    }
    Ok(out)
}

struct Parser<'a> {
    s: &'a [u8],
    at: usize,
    file: &'a str,
}

impl Parser<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.at).copied()
    }
    fn next(&mut self) -> Option<u8> {
        let b = self.peek();
        self.at += 1;
        b
    }
    fn blank(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\n' | b'\r' | b'\t')) {
            self.at += 1;
        }
    }
    fn error(&self, wanted: &str) -> String {
        let line = 1 + self.s[..self.at.min(self.s.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        format!(
            "{}: line {line}: expected {wanted} (a catalog is one JSON object of strings)",
            self.file
        )
    }
    fn expect(&mut self, b: u8) -> Result<(), String> {
        if self.next() == Some(b) {
            Ok(())
        } else {
            Err(self.error(&format!("'{}'", b as char)))
        }
    }
    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out: Vec<u8> = Vec::new();
        loop {
            match self.next() {
                None => return Err(self.error("a closing '\"'")),
                Some(b'"') => break,
                Some(b'\\') => match self.next() {
                    Some(b'"') => out.push(b'"'),
                    Some(b'\\') => out.push(b'\\'),
                    Some(b'/') => out.push(b'/'),
                    Some(b'n') => out.push(b'\n'),
                    Some(b't') => out.push(b'\t'),
                    Some(b'r') => out.push(b'\r'),
                    Some(b'u') => {
                        let c = self.hex4()?;
                        let c = if (0xd800..0xdc00).contains(&c) {
                            if self.next() != Some(b'\\') || self.next() != Some(b'u') {
                                return Err(self.error("a low surrogate"));
                            }
                            let lo = self.hex4()?;
                            0x10000 + ((c - 0xd800) << 10) + (lo.wrapping_sub(0xdc00) & 0x3ff)
                        } else {
                            c
                        };
                        let ch = char::from_u32(c).ok_or_else(|| self.error("a character"))?;
                        out.extend_from_slice(ch.encode_utf8(&mut [0; 4]).as_bytes());
                    }
                    _ => return Err(self.error("an escape")),
                },
                Some(b) if b < 0x20 => return Err(self.error("no control character")),
                Some(b) => out.push(b),
            }
        }
        String::from_utf8(out).map_err(|_| self.error("UTF-8"))
    }
    fn hex4(&mut self) -> Result<u32, String> {
        let end = self.at + 4;
        let digits = self
            .s
            .get(self.at..end)
            .and_then(|d| std::str::from_utf8(d).ok())
            .and_then(|d| u32::from_str_radix(d, 16).ok())
            .ok_or_else(|| self.error("four hex digits"))?;
        self.at = end;
        Ok(digits)
    }
}

/// A catalog as compact JSON (the file the page fetches).
pub fn to_json(c: &Catalog) -> String {
    let quote = |s: &str| {
        let mut q = String::with_capacity(s.len() + 2);
        q.push('"');
        for ch in s.chars() {
            match ch {
                '"' => q.push_str("\\\""),
                '\\' => q.push_str("\\\\"),
                '\n' => q.push_str("\\n"),
                c if (c as u32) < 0x20 => q.push_str(&format!("\\u{:04x}", c as u32)),
                c => q.push(c),
            }
        }
        q.push('"');
        q
    };
    let body: Vec<String> = c
        .iter()
        .map(|(k, v)| format!("{}:{}", quote(k), quote(v)))
        .collect();
    format!("{{{}}}", body.join(","))
}

type Lookup = Rc<HashMap<String, String>>;

thread_local! {
    static CATALOG: RefCell<Option<Lookup>> = const { RefCell::new(None) };
}

/// Makes `json` (a catalog, as the page fetched it) the one [`tr`] reads; a text that is not
/// a catalog is refused and the catalog in use kept.
pub fn set_catalog(json: &str) -> Result<(), String> {
    let c = parse(json, "catalog")?;
    CATALOG.with(|cell| *cell.borrow_mut() = Some(Rc::new(c.into_iter().collect())));
    Ok(())
}

/// The catalog in use: the one set, else (natively) English.
fn catalog() -> Option<Lookup> {
    CATALOG.with(|cell| {
        let mut c = cell.borrow_mut();
        if c.is_none() {
            *c = english();
        }
        c.clone()
    })
}

#[cfg(not(target_arch = "wasm32"))]
fn english() -> Option<Lookup> {
    const EN: &str = include_str!("../../../web/i18n/en.json");
    let c = parse(EN, "web/i18n/en.json").expect("web/i18n/en.json is a catalog");
    Some(Rc::new(c.into_iter().collect()))
}

#[cfg(target_arch = "wasm32")]
fn english() -> Option<Lookup> {
    None
}

/// The message of `key` in the catalog in use; the key itself when there is none (the
/// catalogs' test keeps every key the code names in every catalog).
pub fn tr(key: &str) -> String {
    catalog()
        .and_then(|c| c.get(key).cloned())
        .unwrap_or_else(|| key.to_string())
}

/// A catalog key named where its text is not looked up at once (a cue chosen now, shown
/// later): the catalogs' test finds the keys the code names by `tr(`, `trf!(` and `text_key(`.
pub const fn text_key(k: &'static str) -> &'static str {
    k
}

/// [`trf()`] with its values of any displayable types:
/// `trf!("obs.pulled", [("went", &went), ("mean", &mean_text)])`.
#[macro_export]
macro_rules! trf {
    ($key:expr, [$(($name:expr, $value:expr $(,)?)),* $(,)?] $(,)?) => {
        $crate::trf($key, &[$(($name, $value as &dyn ::std::fmt::Display)),*])
    };
}

/// The message of `key` with each `{name}` of `args` filled in.
pub fn trf(key: &str, args: &[(&str, &dyn Display)]) -> String {
    let mut out = tr(key);
    for (name, value) in args {
        out = out.replace(&format!("{{{name}}}"), &value.to_string());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_catalog_parses_with_its_escapes_and_writes_back_the_same() {
        let c = parse(
            "{ \"a\": \"x \\\"q\\\" \\u00e9 \\ud83d\\ude00\\n\", \"b.c\": \"操作力\" }",
            "t",
        )
        .unwrap();
        assert_eq!(c[0], ("a".into(), "x \"q\" é 😀\n".into()));
        assert_eq!(c[1].1, "操作力");
        assert_eq!(parse(&to_json(&c), "t").unwrap(), c);
    }

    #[test]
    fn the_texts_are_english_natively_and_the_set_catalog_s_otherwise() {
        assert_eq!(tr("page.h11"), "Power Assist Lab");
        assert_eq!(tr("no.such.key"), "no.such.key");
        set_catalog("{\"page.h11\": \"パワーアシスト\", \"x\": \"{a} と {b}、{a}\"}").unwrap();
        assert_eq!(tr("page.h11"), "パワーアシスト");
        assert_eq!(trf!("x", [("a", &1.5), ("b", &"β")]), "1.5 と β、1.5");
        assert!(set_catalog("[1]").is_err());
        assert_eq!(
            tr("page.h11"),
            "パワーアシスト",
            "a refused catalog keeps the one in use"
        );
    }

    #[test]
    fn a_broken_catalog_names_its_file_and_line() {
        let e = parse("{\n\"a\": 1}", "web/i18n/xx.json").unwrap_err();
        assert!(e.contains("web/i18n/xx.json: line 2"), "{e}");
        let e = parse("{\"a\": \"1\", \"a\": \"2\"}", "f").unwrap_err();
        assert!(e.contains("\"a\" is there twice"), "{e}");
    }
}
