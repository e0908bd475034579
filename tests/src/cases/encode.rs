//! Conformance of kernels/lib/encode.wgsl against src/reference/encode.rs.

use super::{as_f32, f32_bytes, Gpu, Io, Lcg};
use crate::compare::{check_finite, compare_f32, compare_words, Check, Tolerance};
use ddgi::backend::{Backend, BufferKind};
use ddgi::encoding::Encoding;

cases! {
    encode_f32: kernel(crate::kernels::encode::f32_roundtrip) => |gpu| roundtrip(gpu, Encoding::F32);
    encode_f16: kernel(crate::kernels::encode::f16_roundtrip) => |gpu| roundtrip(gpu, Encoding::F16);
    encode_r11g11b10f: kernel(crate::kernels::encode::r11g11b10f_roundtrip)
        => |gpu| roundtrip(gpu, Encoding::R11G11B10F);
    encode_rgb9e5: kernel(crate::kernels::encode::rgb9e5_roundtrip)
        => |gpu| roundtrip(gpu, Encoding::Rgb9e5);
}

/// f16 goes through pack2x16float, whose rounding GLSL.std.450 leaves to
/// the implementation (nearest or toward zero): one step of the 16-bit
/// code. Decoding half to f32 is exact, so decoded values are compared
/// with the twin's decode of the GPU's own words, bit for bit.
const F16_WORDS: Tolerance = Tolerance {
    ulp: 1,
    abs: 0.0,
    reason: "f32->f16 rounding mode is implementation-defined: one half-step",
};

const DECODE_EXACT: Tolerance = Tolerance {
    ulp: 0,
    abs: 0.0,
    reason: "decoding builds the f32 from its bits, or multiplies by an exact power of two",
};

/// Colours at every boundary of every format.
fn hard_colours() -> Vec<[f32; 3]> {
    let mut c = vec![
        [0.0, -0.0, 0.0],
        [1e-40, -1e-40, f32::from_bits(1)],
        [f32::MIN_POSITIVE, 1e-30, 1e-10],
        // Around the smallest f16 / 6-bit / 5-bit subnormals.
        [5.960_464_5e-8, 2.980_232_2e-8, 9.536_743e-7],
        [4.768_371_6e-7, 1.907_348_6e-6, 6.103_515_6e-5],
        [0.25, 0.5, 1.0],
        [1.0 + 1.0 / 2048.0, 1.0 + 3.0 / 2048.0, 1.0 + 1.0 / 64.0],
        [3.7, 0.01, 120.0],
        [511.9, 0.0, 0.0],
        // Largest finite values of each format, and just above.
        [65504.0, 65024.0, 64512.0],
        [65408.0, 65408.0, 65408.0],
        [65520.0, 65536.0, 65000.0],
        [1e5, 1e9, 3e38],
        [f32::MAX, f32::MAX, f32::MAX],
        [f32::INFINITY, f32::NEG_INFINITY, f32::NAN],
        [-1.0, -65504.0, -1e9],
        [-f32::NAN, f32::NAN, -0.5],
    ];
    let mut rng = Lcg::new(4);
    for _ in 0..2048 {
        // Magnitudes spread over 2^-30 .. 2^20, some negative.
        c.push(std::array::from_fn(|_| {
            let exponent = (rng.next_u32() % 50) as i32 - 30;
            let sign = if rng.next_u32().is_multiple_of(8) {
                -1.0
            } else {
                1.0
            };
            sign * (1.0 + rng.next_signed().abs()) * 2f32.powi(exponent)
        }));
    }
    c
}

pub(crate) fn roundtrip<B: Backend>(
    gpu: &mut Gpu<'_, B>,
    encoding: Encoding,
) -> Result<Vec<Check>, String> {
    let colours = hard_colours();
    let n = colours.len();
    let input: Vec<f32> = colours
        .iter()
        .flat_map(|c| [c[0], c[1], c[2], 0.0])
        .collect();
    let out = gpu.run(
        &[
            (0, Io::Input(BufferKind::Storage, f32_bytes(&input))),
            (1, Io::Output(16 * n)),
            (2, Io::Output(16 * n)),
        ],
        n as u32,
    )?;
    let words_per = encoding.words();
    let got_words: Vec<u32> = out[0]
        .chunks(4)
        .flat_map(|w| w[..words_per].to_vec())
        .collect();
    let want_words: Vec<u32> = colours.iter().flat_map(|c| encoding.encode(*c)).collect();
    let got_decoded: Vec<f32> = as_f32(&out[1])
        .chunks(4)
        .flat_map(|v| [v[0], v[1], v[2]])
        .collect();
    let want_decoded: Vec<f32> = got_words
        .chunks(words_per)
        .flat_map(|w| encoding.decode(w))
        .collect();
    let label = |i: usize| format!("{:?}", colours[i / words_per]);
    let words = match encoding {
        Encoding::F16 => compare_words("words", &got_words, &want_words, 1, F16_WORDS, label),
        _ => compare_words("words", &got_words, &want_words, 0, Tolerance::EXACT, label),
    };
    // Saturation: nothing decodes above the format's largest value.
    let max = encoding.max_values();
    let over = got_decoded
        .iter()
        .enumerate()
        .filter(|(i, x)| x.abs() > max[i % 3])
        .count();
    let mut saturation = check_finite("decoded finite", &got_decoded);
    saturation.failures += over;
    if over > 0 {
        saturation.worst = Some(format!("{over} values above {max:?}"));
    }
    Ok(vec![
        words,
        compare_f32("decoded", &got_decoded, &want_decoded, DECODE_EXACT, |i| {
            format!("{:?}", colours[i / 3])
        }),
        saturation,
    ])
}
