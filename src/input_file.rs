//! Reading a user's input file whole, bounded (issue 23 class 8: no hang on a huge or endless
//! input). Every reader of a scenario, survey, lab table, WITSML object, measured or rig log,
//! sweep file or points file reads through [`read_input`]: a path that is not a regular file
//! (a device such as `/dev/zero`, a FIFO, a socket) is refused before it is opened, since
//! reading it could block or never end, and a file larger than [`MAX_INPUT_BYTES`] is
//! refused before it is read. The callers wrap the error with their file's name.

use std::io::{Error, ErrorKind, Read};
use std::path::Path;

/// The largest input file read (bytes): 1 GiB, above any real scenario, survey or rig log (a
/// day of a 1 Hz rig log as CSV is about 9 MB; the largest Volve WITSML log part 12 MB).
pub const MAX_INPUT_BYTES: u64 = 1 << 30;

/// The bytes of the regular file at `path`, at most [`MAX_INPUT_BYTES`]; an error of kind
/// `InvalidInput` (saying what to give instead) for a device, FIFO or socket, or a larger file.
pub fn read_input(path: &Path) -> std::io::Result<Vec<u8>> {
    let kind = std::fs::metadata(path)?.file_type();
    if kind.is_dir() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "is a folder: give a file",
        ));
    }
    if !kind.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "is not a regular file (a device, FIFO or socket, which may never end): save the data to a file and give that",
        ));
    }
    let too_large = |bytes: u64| {
        Error::new(
            ErrorKind::InvalidInput,
            format!(
                "is larger than the {} MiB an input may have ({bytes} bytes): split it or give the part needed",
                MAX_INPUT_BYTES >> 20
            ),
        )
    };
    let file = std::fs::File::open(path)?;
    let declared = file.metadata()?.len();
    if declared > MAX_INPUT_BYTES {
        return Err(too_large(declared));
    }
    let mut bytes = Vec::with_capacity(declared as usize);
    // A file that grows while it is read (a log being written) stops at the bound too.
    file.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

/// [`read_input`] as UTF-8 text; invalid UTF-8 is an `InvalidData` error naming the byte
/// offset.
pub fn read_input_text(path: &Path) -> std::io::Result<String> {
    String::from_utf8(read_input(path)?).map_err(|e| {
        Error::new(
            ErrorKind::InvalidData,
            format!(
                "is not UTF-8 text (byte {} is not valid UTF-8)",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_fifos_and_folders_are_refused_and_files_read() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("a.toml");
        std::fs::write(&file, "x = 1\n").unwrap();
        assert_eq!(read_input(&file).unwrap(), b"x = 1\n");
        let e = read_input(Path::new("/dev/zero")).unwrap_err();
        assert!(e.to_string().contains("not a regular file"), "{e}");
        let e = read_input(dir.path()).unwrap_err();
        assert!(e.to_string().contains("is a folder"), "{e}");
        assert!(read_input(&dir.path().join("missing")).is_err());
        // A sparse file just above the bound is refused from its size, before it is read.
        let huge = dir.path().join("huge.csv");
        std::fs::File::create(&huge)
            .unwrap()
            .set_len(MAX_INPUT_BYTES + 1)
            .unwrap();
        let e = read_input(&huge).unwrap_err();
        assert!(e.to_string().contains("larger than the 1024 MiB"), "{e}");
    }
}
