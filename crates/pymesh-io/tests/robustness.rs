//! Damaged inputs never panic: every truncation and many byte mutations of valid files
//! of every format and encoding, and random bytes, give a mesh or a one-line error.

use pymesh_core::{Domain, Mesh};
use pymesh_io::{Format, ReadOptions, WriteOptions, read_mesh};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
}

fn sample() -> Mesh {
    let v = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 1., 1., 1.];
    let mut m =
        Mesh::from_faces(3, v, vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 1, 4, 2], 3).unwrap();
    m.set_attribute("vertex_red", Domain::Vertex, 1, vec![1., 2., 3., 4., 5.])
        .unwrap();
    m.set_attribute("face_uv", Domain::Face, 2, (0..10).map(f64::from).collect())
        .unwrap();
    m
}

fn check(bytes: &[u8], f: Format) {
    if let Err(e) = read_mesh(bytes, f, &ReadOptions::default()) {
        let s = e.to_string();
        assert!(!s.is_empty() && !s.contains('\n'), "{f}: {s:?}");
    }
}

#[test]
fn truncations_and_mutations_never_panic() {
    let m = sample();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for &f in Format::all() {
        for ascii in [false, true] {
            let opts = WriteOptions {
                ascii,
                ..WriteOptions::default()
            };
            // Formats that hold no mesh (or not this mesh's attributes) refuse it cleanly.
            let Ok(parts) = pymesh_io::write_mesh_parts(&m, f, &opts) else {
                continue;
            };
            let out = parts[0].bytes.clone();
            for n in 0..=out.len() {
                check(&out[..n], f);
            }
            for _ in 0..2000 {
                let mut b = out.clone();
                for _ in 0..1 + rng.next() % 4 {
                    let i = (rng.next() as usize) % b.len();
                    b[i] = match rng.next() % 4 {
                        0 => rng.next() as u8,
                        1 => b"0123456789-. \n"[(rng.next() % 14) as usize],
                        2 => 0xFF,
                        _ => b'9',
                    };
                }
                check(&b, f);
            }
        }
    }
}

#[test]
fn random_bytes_never_panic() {
    let mut rng = Rng(42);
    for len in [1usize, 3, 4, 5, 83, 84, 85, 134, 1000, 4096] {
        for _ in 0..50 {
            let b: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
            for &f in Format::all() {
                check(&b, f);
            }
            let _ = Format::sniff(&b);
        }
    }
    // Text-like garbage with valid headers.
    for head in ["ply\nformat ascii 1.0\n", "OFF\n", "solid x\n", "v 0 0 0\n"] {
        for _ in 0..200 {
            let mut b = head.as_bytes().to_vec();
            let alphabet = b"0123456789 -.\nfvlement xyz#/";
            b.extend((0..200).map(|_| alphabet[(rng.next() % alphabet.len() as u64) as usize]));
            for &f in Format::all() {
                check(&b, f);
            }
        }
    }
}

/// Fuzz finding (read_ply, session 7): a face index of many digits overflowed the
/// digit accumulator of the ASCII PLY fast path (and OBJ's, which shares the idea).
/// Long indices must fall back to the tokenizing parse and be reported.
#[test]
fn long_digit_indices_are_errors_not_overflows() {
    let digits = "9".repeat(40);
    let ply = format!(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n\
         property double z\nelement face 1\nproperty list uchar int vertex_indices\n\
         end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 {digits}\n"
    );
    let e = read_mesh(ply.as_bytes(), Format::Ply, &ReadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("line 13"), "{e}");
    let ply = ply.replace(&format!("3 0 1 {digits}"), &format!("{digits} 0 1 2"));
    read_mesh(ply.as_bytes(), Format::Ply, &ReadOptions::default()).unwrap_err();
    for face in [
        format!("f 1 2 {digits}"),
        format!("f 1/{digits} 2 3"),
        format!("f 1//{digits} 2 3"),
    ] {
        // Over a megabyte, so that OBJ's chunked one-pass parse (the fast path) runs.
        let obj = format!("{}{face}\n", "v 0 0 0\n".repeat(140_000));
        let e = read_mesh(obj.as_bytes(), Format::Obj, &ReadOptions::default()).unwrap_err();
        assert!(e.to_string().contains("line 140001"), "{face}: {e}");
    }
}
