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

pub use power_assist_i18n::{parse, to_json, Catalog};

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
