//! Line breaking for the text a canvas draws (the scene's cue): at spaces, and between the
//! characters of Japanese or Chinese text, which has none; never before a closing mark (、。）」)
//! nor after an opening one (（「), as Japanese typesetting breaks.

/// Whether a line may not start with `c`.
fn closing(c: char) -> bool {
    "、。，．）」』】！？：；ー々ぁぃぅぇぉっゃゅょァィゥェォッャュョ".contains(c)
}

/// Whether a line may not end with `c`.
fn opening(c: char) -> bool {
    "（「『【".contains(c)
}

/// A character of a script written without spaces between words.
fn unspaced(c: char) -> bool {
    matches!(u32::from(c), 0x3000..=0x9FFF | 0xF900..=0xFAFF | 0xFF00..=0xFFEF)
}

/// `text` broken into the fewest lines, greedily, for which `fits` holds; a piece that cannot
/// be broken and does not fit alone has a line of its own.
pub fn wrap(text: &str, fits: impl Fn(&str) -> bool) -> Vec<String> {
    // The pieces between break opportunities, each with whether a space comes before it.
    let mut pieces: Vec<(bool, String)> = Vec::new();
    let mut space = false;
    let mut prev: Option<char> = None;
    for c in text.chars() {
        if c == ' ' {
            space = true;
            prev = None;
            continue;
        }
        let joined =
            prev.is_some_and(|p| !(unspaced(p) || unspaced(c)) || closing(c) || opening(p));
        match pieces.last_mut() {
            Some((_, piece)) if joined && !space => piece.push(c),
            _ => pieces.push((space && !pieces.is_empty(), c.to_string())),
        }
        space = false;
        prev = Some(c);
    }
    let mut lines: Vec<String> = Vec::new();
    for (spaced, piece) in pieces {
        if let Some(line) = lines.last_mut() {
            let longer = format!("{line}{}{piece}", if spaced { " " } else { "" });
            if fits(&longer) {
                *line = longer;
                continue;
            }
        }
        lines.push(piece);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::wrap;

    /// Each character one unit wide.
    fn within(n: usize) -> impl Fn(&str) -> bool {
        move |s: &str| s.chars().count() <= n
    }

    #[test]
    fn english_breaks_at_spaces() {
        assert_eq!(
            wrap("drag the weight down, or hold", within(12)),
            ["drag the", "weight down,", "or hold"]
        );
    }

    #[test]
    fn japanese_breaks_between_characters_but_not_before_a_closing_mark() {
        // The defect: a Japanese cue, with no spaces, was one word and ran off the canvas.
        let lines = wrap(
            "おもりを下へドラッグするか、「↓ 下へ押す」を押し続けてください",
            within(8),
        );
        assert!(lines.iter().all(|l| l.chars().count() <= 8), "{lines:?}");
        assert_eq!(
            lines.concat().replace(' ', ""),
            "おもりを下へドラッグするか、「↓下へ押す」を押し続けてください"
        );
        for l in &lines {
            let first = l.chars().next().unwrap();
            let last = l.chars().last().unwrap();
            assert!(!"、。」".contains(first) && last != '「', "{lines:?}");
        }
        assert_eq!(
            wrap("A/D が 66 rad/s で飽和", within(8)),
            ["A/D が 66", "rad/s で飽", "和"]
        );
    }
}
