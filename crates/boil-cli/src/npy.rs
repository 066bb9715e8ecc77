//! NumPy `.npy` files (format version 1.0): a magic string, a header that
//! is a Python dict literal, then the raw little-endian data. Readable by
//! `numpy.load` and, being this simple, by a few lines of any language.

/// One field of a structured record: name and NumPy type string.
pub struct Field {
    /// Field name.
    pub name: &'static str,
    /// NumPy dtype, e.g. `<f4`, `<u4`, `|u1`.
    pub dtype: &'static str,
}

/// The bytes of an `.npy` file with the given dtype descriptor, shape and
/// raw little-endian payload.
fn npy(descr: &str, shape: &[usize], payload: &[u8]) -> Vec<u8> {
    let shape = match shape {
        [n] => format!("({n},)"),
        _ => format!("({})", shape.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(", ")),
    };
    let mut header = format!("{{'descr': {descr}, 'fortran_order': False, 'shape': {shape}, }}");
    // Pad with spaces so that magic (6) + version (2) + length (2) + header
    // + '\n' is a multiple of 64.
    let unpadded = 10 + header.len() + 1;
    header.push_str(&" ".repeat((64 - unpadded % 64) % 64));
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + payload.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(payload);
    out
}

/// A C-order f32 array of `shape`.
pub fn f32_array(shape: &[usize], data: &[f32]) -> Vec<u8> {
    debug_assert_eq!(shape.iter().product::<usize>(), data.len());
    let mut payload = Vec::with_capacity(4 * data.len());
    for v in data {
        payload.extend_from_slice(&v.to_le_bytes());
    }
    npy("'<f4'", shape, &payload)
}

/// A 1-D array of `n` packed records with `fields`; `payload` holds the
/// records back to back.
pub fn records(fields: &[Field], n: usize, payload: &[u8]) -> Vec<u8> {
    let descr =
        fields.iter().map(|f| format!("('{}', '{}')", f.name, f.dtype)).collect::<Vec<_>>().join(", ");
    npy(&format!("[{descr}]"), &[n], payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_is_aligned_and_parsable() {
        let bytes = f32_array(&[2, 3], &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
        let hlen = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
        assert_eq!((10 + hlen) % 64, 0);
        let header = std::str::from_utf8(&bytes[10..10 + hlen]).unwrap();
        assert!(header.contains("'shape': (2, 3)"));
        assert!(header.ends_with('\n'));
        assert_eq!(bytes.len(), 10 + hlen + 24);
        assert_eq!(&bytes[10 + hlen..10 + hlen + 4], &1.0f32.to_le_bytes());
    }
}
