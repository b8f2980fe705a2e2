//! The paper's Tables 3 and 4 as printed (spec §10.1, "." typos removed), and its t̄.

use crate::sim::control::ControllerKind;

/// One method's row: ISE, IAE, ITAE, each over x, y, z, φ, θ, ψ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperRow {
    /// The method.
    pub method: ControllerKind,
    /// ISE per output.
    pub ise: [f64; 6],
    /// IAE per output.
    pub iae: [f64; 6],
    /// ITAE per output.
    pub itae: [f64; 6],
}

/// Table 3: scenario 1 (40 % sinusoidal loss on actuators 2 and 3).
pub const TABLE_3: [PaperRow; 4] = [
    PaperRow {
        method: ControllerKind::Asmc,
        ise: [90.17, 915.0, 1.188, 1.236, 0.002245, 0.5868],
        iae: [27.35, 3.129, 1.162, 1.268, 0.07129, 0.7905],
        itae: [868.0, 76.37, 17.76, 3.761, 1.369, 0.4188],
    },
    PaperRow {
        method: ControllerKind::Ftsmc,
        ise: [11040.0, 390.15, 3.254, 0.5127, 0.004933, 0.5559],
        iae: [828.4, 62.1, 1.496, 1.133, 0.05958, 0.774],
        itae: [5312.0, 81.76, 13.79, 9.218, 0.5146, 0.3896],
    },
    PaperRow {
        method: ControllerKind::Abtsmc,
        ise: [13.35, 0.2575, 1.211, 1.414, 0.001146, 0.6035],
        iae: [19.268, 3.1, 1.405, 1.847, 0.0506, 0.776],
        itae: [479.3, 73.26, 25.51, 5.113, 0.9975, 0.3771],
    },
    PaperRow {
        method: ControllerKind::Abftsmc,
        ise: [11.6, 0.01381, 1.173, 0.3965, 0.00081, 0.4428],
        iae: [11.27, 0.2956, 1.055, 0.89, 0.03881, 0.7498],
        itae: [433.6, 12.56, 0.37818, 1.096, 0.2571, 0.3672],
    },
];

/// Table 4: scenario 2 (50 % step loss on actuators 1 and 2).
pub const TABLE_4: [PaperRow; 4] = [
    PaperRow {
        method: ControllerKind::Asmc,
        ise: [95.92, 1.791, 1.187, 1.419, 0.0008, 0.6196],
        iae: [29.12, 3.033, 1.364, 1.282, 0.07129, 0.8093],
        itae: [951.6, 8116.0, 68.18, 9.631, 2.387, 0.4136],
    },
    PaperRow {
        method: ControllerKind::Ftsmc,
        ise: [11045.0, 3960.0, 1.162, 0.5541, 0.04088, 0.6026],
        iae: [826.1, 16.23, 1.523, 1.33, 0.1405, 1.078],
        itae: [5216.0, 74.67, 18.185, 12.35, 4.432, 0.3764],
    },
    PaperRow {
        method: ControllerKind::Abtsmc,
        ise: [15.52, 0.2473, 1.207, 1.239, 0.00229, 0.6031],
        iae: [19.26, 2.932, 1.162, 1.926, 0.08221, 0.778],
        itae: [476.0, 65.18, 17.62, 5.766, 3.492, 0.386],
    },
    PaperRow {
        method: ControllerKind::Abftsmc,
        ise: [11.51, 0.01593, 0.4741, 0.4741, 0.0007, 0.442],
        iae: [11.48, 0.3401, 1.044, 0.9746, 0.04334, 0.775],
        itae: [442.4, 14.49, 13.46, 3.969, 0.7044, 0.3448],
    },
];

/// The paper's t̄ (both scenarios): z, φ, θ, ψ (s).
pub const T_BAR_S: [f64; 4] = [0.865, 2.1, 1.4, 1.38];

/// The paper's row for `method` in scenario `n` (1 or 2), if it has one.
pub fn row(n: u8, method: ControllerKind) -> Option<&'static PaperRow> {
    let table: &[PaperRow] = if n == 1 { &TABLE_3 } else { &TABLE_4 };
    table.iter().find(|r| r.method == method)
}
