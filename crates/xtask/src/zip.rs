//! A zip archive of a folder, for a teacher who uploads the site to a host: stored (the
//! files that compress are in it compressed already, as `.gz` and `.br`), UTF-8 names, every
//! date 1980-01-01 so that the same build gives the same bytes. Small enough to keep the
//! xtask free of a compression crate.

use std::path::Path;

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as zip stores it.
pub fn crc32(data: &[u8]) -> u32 {
    let mut table = [0u32; 256];
    for (i, slot) in table.iter_mut().enumerate() {
        let mut c = i as u32;
        for _ in 0..8 {
            c = if c & 1 == 1 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
        *slot = c;
    }
    !data.iter().fold(!0u32, |c, &b| {
        table[((c ^ u32::from(b)) & 0xFF) as usize] ^ (c >> 8)
    })
}

/// The archive of `files` (name inside the archive, contents), in that order.
pub fn archive(files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut central = Vec::new();
    for (name, data) in files {
        let size = u32::try_from(data.len()).map_err(|_| format!("zip: {name} is over 4 GB"))?;
        let offset = u32::try_from(out.len()).map_err(|_| "zip: the archive is over 4 GB")?;
        let name_len =
            u16::try_from(name.len()).map_err(|_| format!("zip: the name {name} is too long"))?;
        let crc = crc32(data);
        // version needed 2.0, UTF-8 names, stored, 1980-01-01 00:00
        let common = |v: &mut Vec<u8>| {
            for x in [20u16, 0x0800, 0, 0, 0x21] {
                v.extend_from_slice(&x.to_le_bytes());
            }
            for x in [crc, size, size] {
                v.extend_from_slice(&x.to_le_bytes());
            }
            v.extend_from_slice(&name_len.to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes()); // no extra field
        };
        out.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        common(&mut out);
        out.extend_from_slice(name.as_bytes());
        out.extend_from_slice(data);
        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&20u16.to_le_bytes()); // made by: 2.0
        common(&mut central);
        for x in [0u16, 0, 0] {
            central.extend_from_slice(&x.to_le_bytes()); // comment, disk, internal attributes
        }
        central.extend_from_slice(&0u32.to_le_bytes()); // external attributes
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name.as_bytes());
    }
    let count = u16::try_from(files.len()).map_err(|_| "zip: over 65,535 files")?;
    let start = u32::try_from(out.len()).map_err(|_| "zip: the archive is over 4 GB")?;
    let length = u32::try_from(central.len()).map_err(|_| "zip: the directory is over 4 GB")?;
    out.extend_from_slice(&central);
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    for x in [0u16, 0, count, count] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    out.extend_from_slice(&length.to_le_bytes());
    out.extend_from_slice(&start.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes()); // no comment
    Ok(out)
}

/// Every file of `dir` (not its sub-folders: the site is flat), sorted by name, into the
/// archive `zip`, each under `prefix/`.
pub fn zip_folder(dir: &Path, prefix: &str, zip: &Path) -> Result<(), String> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(|e| format!("zip: {}: {e}", dir.display()))? {
        let path = entry.map_err(|e| format!("zip: {e}"))?.path();
        if !path.is_file() {
            continue;
        }
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .ok_or_else(|| format!("zip: {} is not UTF-8", path.display()))?;
        let data = std::fs::read(&path).map_err(|e| format!("zip: {}: {e}", path.display()))?;
        files.push((format!("{prefix}/{name}"), data));
    }
    files.sort();
    std::fs::write(zip, archive(&files)?).map_err(|e| format!("zip: {}: {e}", zip.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_is_the_standard_one() {
        // The check value of CRC-32/ISO-HDLC.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    /// Python's zipfile, an independent reader, opens the archive, finds each file's CRC
    /// right and reads back the same bytes.
    #[test]
    fn python_reads_the_archive_back() {
        let dir = std::env::temp_dir().join(format!("xtask-zip-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("index.html"), "<p>é</p>").unwrap();
        std::fs::write(dir.join("app.js"), vec![7u8; 70_000]).unwrap();
        let zip = dir.with_extension("zip");
        zip_folder(&dir, "lab", &zip).unwrap();
        let check = "import sys, zipfile\nz = zipfile.ZipFile(sys.argv[1])\nassert z.testzip() is None\nprint(','.join(f'{i.filename}:{i.file_size}' for i in z.infolist()))\nassert z.read('lab/index.html').decode() == '<p>é</p>'";
        let out = std::process::Command::new("python3")
            .args(["-c", check, &zip.to_string_lossy()])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(
            String::from_utf8_lossy(&out.stdout).trim(),
            "lab/app.js:70000,lab/index.html:9"
        );
        // The same folder gives the same bytes.
        let first = std::fs::read(&zip).unwrap();
        zip_folder(&dir, "lab", &zip).unwrap();
        assert_eq!(std::fs::read(&zip).unwrap(), first);
        std::fs::remove_dir_all(&dir).unwrap();
        std::fs::remove_file(&zip).unwrap();
    }
}
