//! Where a byte offset falls in a TOML file's lines: the key of its line and
//! the `[[joints]]` table around it, read from the text as written.

/// The key whose line holds byte `offset`, if that line is `key = …`.
pub(super) fn key_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next()?;
    let (key, _) = line.split_once('=')?;
    let key = key.trim();
    (!key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')).then(|| key.to_string())
}

/// Which `[[joints]]` table (0-based, and its name if it has one) byte `offset` falls in.
pub(super) fn joint_at(text: &str, offset: usize) -> Option<(usize, Option<String>)> {
    let mut index = None;
    let mut name = None;
    let mut pos = 0;
    for line in text.split_inclusive('\n') {
        let start = pos;
        pos += line.len();
        let trimmed = line.trim();
        if start > offset {
            // Past the fault: only look for the joint's name further down its table.
            if trimmed.starts_with('[') {
                break;
            }
        } else if trimmed.starts_with('[') {
            if trimmed.starts_with("[[joints]]") {
                index = Some(index.map_or(0, |i| i + 1));
                name = None;
            } else {
                index = None;
            }
            continue;
        }
        if index.is_some() && name.is_none() {
            if let Some((key, value)) = trimmed.split_once('=') {
                if key.trim() == "name" {
                    let v = value.trim();
                    let v = v.split('#').next().unwrap_or(v).trim();
                    name = Some(v.trim_matches('"').trim_matches('\'').to_string());
                }
            }
        }
    }
    index.map(|i| (i, name))
}
