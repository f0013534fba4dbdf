//! The text of a WITSML file: UTF-8, or UTF-16 (XML 1.0 requires a reader to accept both),
//! told apart by the byte order mark or, without one, by the zero bytes around the first `<`.

use super::error::WitsmlError;
use std::path::Path;

/// The byte order of a UTF-16 text.
#[derive(Clone, Copy)]
enum Utf16 {
    Little,
    Big,
}

/// UTF-16 by its byte order mark (FF FE, FE FF) or its first character `<` (3C 00, 00 3C);
/// the length of the mark.
fn utf16_of(bytes: &[u8]) -> Option<(Utf16, usize)> {
    match bytes {
        [0xFF, 0xFE, ..] => Some((Utf16::Little, 2)),
        [0xFE, 0xFF, ..] => Some((Utf16::Big, 2)),
        [b'<', 0, ..] => Some((Utf16::Little, 0)),
        [0, b'<', ..] => Some((Utf16::Big, 0)),
        _ => None,
    }
}

/// The text of `bytes` (the contents of `file`): UTF-16 decoded, else UTF-8; a byte order mark
/// dropped. An error names the file and the offset of the first bad byte, and says to convert
/// the file to UTF-8.
pub fn decode(file: &str, bytes: Vec<u8>) -> Result<String, WitsmlError> {
    let bad = |message: String| WitsmlError::NotXml {
        file: file.to_string(),
        line: 1,
        column: 1,
        message,
    };
    let Some((order, mark)) = utf16_of(&bytes) else {
        let text = String::from_utf8(bytes).map_err(|e| {
            bad(format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ))
        })?;
        return Ok(match text.starts_with('\u{feff}') {
            true => text['\u{feff}'.len_utf8()..].to_string(),
            false => text,
        });
    };
    let body = &bytes[mark..];
    if body.len() % 2 != 0 {
        return Err(bad(format!(
            "UTF-16 text of an odd number of bytes ({}): the file is cut short; convert it to UTF-8",
            bytes.len()
        )));
    }
    let mut text = String::with_capacity(body.len() / 2);
    for (k, c) in char::decode_utf16(units(body, order)).enumerate() {
        match c {
            Ok(c) => text.push(c),
            Err(_) => {
                return Err(bad(format!(
                    "invalid UTF-16 (an unpaired surrogate at byte offset {}); convert the file to UTF-8",
                    mark + 2 * k
                )))
            }
        }
    }
    Ok(text)
}

/// The 16-bit units of UTF-16 `body` (an odd last byte ignored).
fn units(body: &[u8], order: Utf16) -> impl Iterator<Item = u16> + '_ {
    body.chunks_exact(2).map(move |pair| match order {
        Utf16::Little => u16::from_le_bytes([pair[0], pair[1]]),
        Utf16::Big => u16::from_be_bytes([pair[0], pair[1]]),
    })
}

/// Whether a file's first non-blank character is `<` (an XML file, UTF-8 or UTF-16), read
/// from its start.
pub fn looks_like_xml(path: &Path) -> bool {
    use std::io::Read;
    // Only a regular file is opened: a FIFO in the folder would block the open.
    if !std::fs::metadata(path).is_ok_and(|m| m.is_file()) {
        return false;
    }
    let mut head = [0u8; 256];
    let n = std::fs::File::open(path)
        .and_then(|mut f| f.read(&mut head))
        .unwrap_or(0);
    let head = &head[..n];
    let text: String = match utf16_of(head) {
        Some((order, mark)) => char::decode_utf16(units(&head[mark..], order))
            .map(|c| c.unwrap_or(char::REPLACEMENT_CHARACTER))
            .collect(),
        None => String::from_utf8_lossy(head).into_owned(),
    };
    text.trim_start_matches('\u{feff}')
        .trim_start()
        .starts_with('<')
}

#[cfg(test)]
mod tests {
    use super::*;

    fn utf16(text: &str, order: Utf16, mark: bool) -> Vec<u8> {
        let mut bytes = Vec::new();
        let units = if mark { "\u{feff}" } else { "" }
            .encode_utf16()
            .chain(text.encode_utf16());
        for u in units {
            bytes.extend(match order {
                Utf16::Little => u.to_le_bytes(),
                Utf16::Big => u.to_be_bytes(),
            });
        }
        bytes
    }

    #[test]
    fn utf16_either_order_with_or_without_a_mark_reads_as_utf8() {
        let xml = "<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n<logs>µ°</logs>";
        for order in [Utf16::Little, Utf16::Big] {
            for mark in [true, false] {
                assert_eq!(decode("f.xml", utf16(xml, order, mark)).unwrap(), xml);
            }
        }
        assert_eq!(
            decode("f.xml", format!("\u{feff}{xml}").into_bytes()).unwrap(),
            xml
        );
    }

    #[test]
    fn broken_utf16_is_refused_by_name() {
        let mut odd = utf16("<logs/>", Utf16::Little, true);
        odd.pop();
        let e = decode("f.xml", odd).unwrap_err().to_string();
        assert!(
            e.contains("f.xml:1:1") && e.contains("UTF-16") && e.contains("convert it to UTF-8"),
            "{e}"
        );
        let mut lone = utf16("<a>", Utf16::Little, false);
        lone.extend(0xD800u16.to_le_bytes());
        let e = decode("f.xml", lone).unwrap_err().to_string();
        assert!(e.contains("unpaired surrogate at byte offset 6"), "{e}");
    }
}
