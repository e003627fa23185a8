//! The key path of a position in a JSON text (`contacts[2].mu`), so that a serde error, which
//! gives only a line and column, can name the field as the document does (`cone_edges: invalid
//! value: integer -1, expected usize`). A small scanner over the raw text: strings (with
//! escapes), objects and arrays; it assumes nothing about the document's schema.

/// One open container on the way to the position.
enum Level {
    /// An object, with the last key read (`None` before the first).
    Object(Option<String>),
    /// An array, with the index of the current element.
    Array(usize),
}

/// The path (`contacts[2].mu`, `grasps[0][1].normal`, `cone_edges`) of the value at 1-based
/// `line` and `column` of `text` (serde_json's error position), or `None` at the top level.
pub fn path_at(text: &str, line: usize, column: usize) -> Option<String> {
    let offset = byte_offset(text, line, column);
    let mut stack: Vec<Level> = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    // Whether the string just read is an object key (read before its `:`).
    let mut expect_key = false;
    while i < bytes.len() && i < offset {
        match bytes[i] {
            b'"' => {
                let start = i + 1;
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                if expect_key && let Some(Level::Object(key)) = stack.last_mut() {
                    *key = Some(text.get(start..i.min(bytes.len()))?.to_string());
                    expect_key = false;
                }
            }
            b'{' => {
                stack.push(Level::Object(None));
                expect_key = true;
            }
            b'[' => stack.push(Level::Array(0)),
            b'}' | b']' => {
                stack.pop();
            }
            b',' => match stack.last_mut() {
                Some(Level::Array(k)) => *k += 1,
                Some(Level::Object(_)) => expect_key = true,
                None => {}
            },
            _ => {}
        }
        i += 1;
    }
    let mut path = String::new();
    for level in &stack {
        match level {
            Level::Object(Some(key)) => {
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(key);
            }
            Level::Object(None) => {}
            Level::Array(k) => path.push_str(&format!("[{k}]")),
        }
    }
    (!path.is_empty()).then_some(path)
}

/// The byte offset of 1-based `line` and `column` (serde_json counts columns in bytes; column
/// 0 is the end of the previous line).
fn byte_offset(text: &str, line: usize, column: usize) -> usize {
    let mut offset = 0;
    for (k, l) in text.split_inclusive('\n').enumerate() {
        if k + 1 == line {
            return (offset + column).min(text.len());
        }
        offset += l.len();
    }
    text.len()
}

#[cfg(test)]
mod tests {
    use super::path_at;

    /// The path at the marker `@` (removed): serde's column of the value's last byte.
    fn at(text: &str) -> Option<String> {
        let k = text.find('@').unwrap();
        let clean = text.replacen('@', "", 1);
        let e = serde_json::from_str::<serde_json::Value>(&clean).err();
        assert!(e.is_none(), "{clean} is valid JSON");
        path_at(&clean, 1, k)
    }

    #[test]
    fn names_nested_keys_and_indices() {
        assert_eq!(at(r#"{"cone_edges": -1@}"#).as_deref(), Some("cone_edges"));
        assert_eq!(
            at(r#"{"contacts": [{"point": [1, 0, 0]}, {"mu": "x"@}]}"#).as_deref(),
            Some("contacts[1].mu")
        );
        assert_eq!(
            at(r#"{"grasps": [[{"a": 1}], [{"b": 2}, {"normal": [0, "\"q,]"@]}]]}"#).as_deref(),
            Some("grasps[1][1].normal[1]")
        );
        assert_eq!(at(r#"{"a": {"b": 1}, "c": 2@}"#).as_deref(), Some("c"));
        assert_eq!(at(r#"[1, 2@]"#).as_deref(), Some("[1]"));
    }

    #[test]
    fn lines_and_the_top_level() {
        let text = "{\n  \"contacts\": [],\n  \"cone_edges\": -1\n}";
        assert_eq!(path_at(text, 3, 19).as_deref(), Some("cone_edges"));
        assert_eq!(path_at("", 1, 0), None);
    }
}
