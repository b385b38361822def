//! PNG files of the view export, written by the `png` crate (already in the page's build
//! through eframe's `image`, so it costs the page little) with its fast compression: a view
//! of flat colours compresses to a small fraction of its 4 bytes per pixel.

/// Encode `rgba` (row-major, `width * height * 4` bytes, unmultiplied alpha) as a PNG file;
/// the error says what was wrong (a buffer of the wrong size, or an empty image).
pub fn encode_rgba(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    let want = width as usize * height as usize * 4;
    if rgba.len() != want {
        return Err(format!(
            "a {width}×{height} image needs {want} bytes of RGBA, got {}",
            rgba.len()
        ));
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Fast);
    let mut w = enc.write_header().map_err(|e| e.to_string())?;
    w.write_image_data(rgba).map_err(|e| e.to_string())?;
    w.finish().map_err(|e| e.to_string())?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decode(file: &[u8]) -> (u32, u32, Vec<u8>) {
        let mut r = png::Decoder::new(std::io::Cursor::new(file))
            .read_info()
            .unwrap();
        let mut buf = vec![0; r.output_buffer_size().unwrap()];
        let info = r.next_frame(&mut buf).unwrap();
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    #[test]
    fn an_image_round_trips() {
        let rgba: Vec<u8> = (0..3 * 2 * 4).map(|i| (i * 37 % 256) as u8).collect();
        let file = encode_rgba(3, 2, &rgba).unwrap();
        assert_eq!(&file[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(decode(&file), (3, 2, rgba));
    }

    #[test]
    fn a_flat_view_compresses() {
        let rgba = [20u8, 30, 40, 255].repeat(640 * 360);
        let file = encode_rgba(640, 360, &rgba).unwrap();
        assert!(file.len() * 50 < rgba.len(), "{} bytes", file.len());
        assert_eq!(decode(&file).2, rgba);
    }

    #[test]
    fn a_wrong_buffer_is_refused() {
        let e = encode_rgba(2, 2, &[0; 15]).unwrap_err();
        assert!(
            e.contains("2×2") && e.contains("16") && e.contains("15"),
            "{e}"
        );
    }
}
