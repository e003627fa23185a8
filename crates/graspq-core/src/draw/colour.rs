//! Colours: a perceptually ordered colour map for values (heat maps, ZQ Fig. 4) and a
//! categorical palette for contacts and bodies.

/// Viridis control points at `t = 0, 1/8, …, 1` (dark purple → yellow); their luminance
/// `0.2126 R + 0.7152 G + 0.0722 B` increases strictly, so the piecewise-linear map does too.
const VIRIDIS: [[f64; 3]; 9] = [
    [68.0, 1.0, 84.0],
    [71.0, 44.0, 122.0],
    [59.0, 81.0, 139.0],
    [44.0, 113.0, 142.0],
    [33.0, 144.0, 141.0],
    [39.0, 173.0, 129.0],
    [92.0, 200.0, 99.0],
    [170.0, 220.0, 50.0],
    [253.0, 231.0, 37.0],
];

/// The viridis colour of `t ∈ [0, 1]` (clamped; NaN is mid-grey): low values dark, high values
/// light, monotone in luminance.
pub fn viridis(t: f64) -> [u8; 3] {
    if t.is_nan() {
        return [128, 128, 128];
    }
    let x = t.clamp(0.0, 1.0) * (VIRIDIS.len() - 1) as f64;
    let k = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    std::array::from_fn(|c| (a[c] + f * (b[c] - a[c])).round() as u8)
}

/// Relative luminance `0.2126 R + 0.7152 G + 0.0722 B` of an 8-bit colour, in `[0, 255]`.
pub fn luminance(rgb: [u8; 3]) -> f64 {
    0.2126 * rgb[0] as f64 + 0.7152 * rgb[1] as f64 + 0.0722 * rgb[2] as f64
}

/// Ten distinguishable colours (matplotlib's "tab10"), cycled by `index`.
pub fn palette(index: usize) -> [u8; 3] {
    const TAB10: [[u8; 3]; 10] = [
        [31, 119, 180],
        [255, 127, 14],
        [44, 160, 44],
        [214, 39, 40],
        [148, 103, 189],
        [140, 86, 75],
        [227, 119, 194],
        [127, 127, 127],
        [188, 189, 34],
        [23, 190, 207],
    ];
    TAB10[index % TAB10.len()]
}

/// `rgb` mixed with white: `amount = 0` is `rgb`, `1` is white.
pub fn tint(rgb: [u8; 3], amount: f64) -> [u8; 3] {
    let a = amount.clamp(0.0, 1.0);
    rgb.map(|c| (c as f64 + a * (255.0 - c as f64)).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_is_monotone_in_luminance() {
        let mut last = -1.0;
        for k in 0..=1000 {
            let l = luminance(viridis(k as f64 / 1000.0));
            // 8-bit rounding may tie neighbours, never reverse them by more than rounding
            assert!(l >= last - 0.5, "t = {}", k as f64 / 1000.0);
            last = last.max(l);
        }
        assert_eq!(viridis(0.0), [68, 1, 84]);
        assert_eq!(viridis(1.0), [253, 231, 37]);
        assert_eq!(viridis(2.0), viridis(1.0));
        let (l0, l1) = (luminance(viridis(0.0)), luminance(viridis(1.0)));
        assert!(l1 - l0 > 150.0);
    }

    #[test]
    fn palette_and_tint() {
        assert_ne!(palette(0), palette(1));
        assert_eq!(palette(10), palette(0));
        assert_eq!(tint([0, 100, 255], 1.0), [255, 255, 255]);
        assert_eq!(tint([0, 100, 255], 0.0), [0, 100, 255]);
    }
}
