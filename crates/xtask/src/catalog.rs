//! The message catalogs (`web/i18n/<lang>.json`, one flat JSON object of strings per
//! language) at build time: each language's written as a compact file of its own, which the
//! page fetches only when it shows that language (the single file carries each inline).
//!
//! index.html marks its texts by key (`data-i18n`, `data-i18n-html`, `data-i18n-<attribute>`)
//! and leaves the marked elements empty: the page fills them from the catalog of the language
//! it shows (web/lib/i18n.js). English is not filled in at build time, so that a page in
//! another language does not also carry the English (the first load's budget holds for every
//! language).

use std::path::Path;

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

/// Every language `web/i18n/` has a catalog for, with its catalog, in order of their codes.
pub fn all(web: &Path) -> Result<Vec<(String, Catalog)>, String> {
    let dir = web.join("i18n");
    let mut langs = Vec::new();
    for entry in std::fs::read_dir(&dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        let Some(lang) = path
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".json"))
        else {
            continue;
        };
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        langs.push((
            lang.to_string(),
            parse(&text, &format!("web/i18n/{lang}.json"))?,
        ));
    }
    langs.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(langs)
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
    fn a_broken_catalog_names_its_file_and_line() {
        let e = parse("{\n\"a\": 1}", "web/i18n/xx.json").unwrap_err();
        assert!(e.contains("web/i18n/xx.json: line 2"), "{e}");
        let e = parse("{\"a\": \"1\", \"a\": \"2\"}", "f").unwrap_err();
        assert!(e.contains("\"a\" is there twice"), "{e}");
    }
}
