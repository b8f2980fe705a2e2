//! The range of every number a scenario file, a session log, a script or a command-line
//! override sets (issue 11, item 5): one table, [`BOUNDS`], each row a documented rule with its
//! reason. The controllers' gains are not here: each law declares its own ranges (issue 13;
//! [`crate::sim::control::builtins`] for the six built-ins). [`super::validate`] checks every typed value against its row, so a file, a session
//! log's edit, a `--h`/`--duration` override and the window's panels obey the same ranges;
//! the README's table is [`markdown_table`] (a test keeps the two equal).
//!
//! The ranges are wide: they hold every vehicle from a gram-scale micro drone to a ten-tonne
//! multirotor and gains far past any tuning, and they keep every value a run computes finite
//! (a 1e300 mass or gain passes `is_finite` but overflows the first product it meets). A gain
//! that must be positive has a positive minimum (mostly 1e-6) rather than an open end at 0:
//! some laws divide by their gains, and 5e-324 is "positive" too.

/// One end of a range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum End {
    /// The end itself is allowed (`<=`).
    Closed(f64),
    /// The end itself is refused (`<`).
    Open(f64),
}

use End::{Closed, Open};

impl End {
    fn value(self) -> f64 {
        match self {
            Closed(v) | Open(v) => v,
        }
    }

    fn sign(self) -> &'static str {
        match self {
            Closed(_) => "<=",
            Open(_) => "<",
        }
    }
}

/// A documented range: the values some keys may take and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// The keys it applies to, as files spell them (`<law>` and `<ch>` stand for any law and
    /// channel; `[i]` for any element).
    pub keys: &'static str,
    /// Lower end.
    pub min: End,
    /// Upper end.
    pub max: End,
    /// The unit, empty for a pure number.
    pub unit: &'static str,
    /// Why the range is what it is.
    pub why: &'static str,
}

impl Bound {
    /// Whether `v` lies in the range (never for NaN).
    pub fn contains(&self, v: f64) -> bool {
        let above = match self.min {
            Closed(lo) => v >= lo,
            Open(lo) => v > lo,
        };
        let below = match self.max {
            Closed(hi) => v <= hi,
            Open(hi) => v < hi,
        };
        above && below
    }

    /// The range as an inequality on `key`, e.g. `0 < mass_kg <= 1e4`.
    pub fn inequality(&self, key: &str) -> String {
        format!(
            "{} {} {key} {} {}",
            number(self.min.value()),
            self.min.sign(),
            self.max.sign(),
            number(self.max.value())
        )
    }

    /// `Ok` when `v` is a finite number in the range, else the rule broken by `key = v`:
    /// `must satisfy 0 < mass_kg <= 1e4 (got 1e300): <why>`.
    pub fn check(&self, key: &str, v: f64) -> Result<(), String> {
        if !v.is_finite() {
            Err(format!("must be a finite number (got {v})"))
        } else if self.contains(v) {
            Ok(())
        } else {
            Err(format!("must satisfy {} (got {}): {}", self.inequality(key), number(v), self.why))
        }
    }
}

/// `v` as messages and the table print it: plain for moderate magnitudes, else `1e300`.
pub fn number(v: f64) -> String {
    let a = v.abs();
    if v != 0.0 && v.is_finite() && !(1e-3..1e5).contains(&a) { format!("{v:e}") } else { format!("{v}") }
}

macro_rules! bounds {
    ($($name:ident: $keys:literal in $min:expr, $max:expr, $unit:literal; $why:literal)*) => {
        $(
            #[doc = concat!("The range of `", $keys, "`: ", $why)]
            pub const $name: Bound = Bound { keys: $keys, min: $min, max: $max, unit: $unit, why: $why };
        )*
        /// Every bound, in the order of the README's table.
        pub const BOUNDS: &[Bound] = &[$($name),*];
    };
}

bounds! {
    DURATION_S: "duration_s" in Open(0.0), Closed(1e6), "s";
        "11.6 days of flight; the 1e8-step limit binds first at any h below 0.01 s"
    H_S: "h_s" in Closed(1e-6), Closed(0.1), "s";
        "the attitude loop's time constants are tens of milliseconds, which a step above 0.1 s cannot resolve; below 1 µs the step limit leaves under 100 s of flight"
    TIME_S: "reference.at_s, reference.points[i].time_s, faults[i].start_s, faults[i].end_s, edit[i].t_s, end_t_s, a script's t" in Closed(0.0), Closed(1e6), "s";
        "a time of the run, which lasts at most 1e6 s (duration_s)"
    GRAVITY: "vehicle.gravity_mps2" in Closed(0.01), Closed(100.0), "m/s²";
        "a small moon's gravity to about 10 g (Jupiter's is 24.8 m/s²)"
    MASS: "vehicle.mass_kg" in Closed(1e-3), Closed(1e4), "kg";
        "from a 1 g micro drone to a 10 t multirotor"
    INERTIA: "vehicle.ix_kgm2, iy_kgm2, iz_kgm2" in Closed(1e-9), Closed(1e4), "kg m²";
        "the span from a gram-scale micro drone to a 10 t vehicle; the attitude accelerations divide by it"
    ROTOR_INERTIA: "vehicle.rotor_inertia_kgm2" in Closed(1e-12), Closed(1.0), "kg m²";
        "a rotor's inertia J_r, from a micro propeller to a 10 t vehicle's rotor"
    ARM: "vehicle.arm_m" in Closed(1e-3), Closed(100.0), "m";
        "1 mm to 100 m from the centre to a rotor"
    THRUST_COEFF: "vehicle.thrust_coeff" in Closed(1e-12), Closed(1.0), "N s²";
        "b: the mixer divides by it (Ω² = thrust / 4b), so a vanishing b overflows the rotor speeds"
    DRAG_COEFF: "vehicle.drag_coeff" in Closed(1e-14), Closed(1.0), "N m s²";
        "d: the mixer divides the yaw input by it"
    OMEGA_MAX: "vehicle.omega_max_radps" in Closed(1.0), Closed(1e5), "rad/s";
        "from a rotor that barely turns to about 1e6 rpm, beyond any motor"
    SCALE: "uncertainty.mass_scale, inertia_scale" in Closed(0.01), Closed(100.0), "";
        "a plant 100 times lighter or heavier than the controllers' model is another vehicle, not an uncertainty"
    LINEAR_DRAG: "uncertainty.linear_drag_nspm" in Closed(0.0), Closed(1e3), "N s/m";
        "a drag that stops a 10 t vehicle in about 10 s"
    AMPLITUDE_SCALE: "disturbance.amplitude_scale" in Closed(0.0), Closed(1e4), "";
        "ten thousand times Table 2's disturbance already throws every controller off at once"
    FREQUENCY_SCALE: "disturbance.frequency_scale" in Closed(0.0), Closed(1e3), "";
        "a thousand times Table 2's frequencies, above what the step h resolves"
    POSITION: "each component of reference.position_m, from_m, to_m, center_m, points[i].position_m" in Closed(-1e6), Closed(1e6), "m";
        "a flight region of ±1000 km around the start: far beyond any test site, and every squared error stays finite"
    YAW: "reference.yaw_rad, reference.points[i].yaw_rad" in Closed(-1e3), Closed(1e3), "rad";
        "an angle: ±1000 rad is 159 turns, more than any yaw command"
    EXTENT: "reference.radius_m, half_width_m, half_height_m" in Closed(1e-3), Closed(1e6), "m";
        "a path from 1 mm across to the ±1000 km flight region"
    PERIOD: "reference.period_s" in Closed(0.1), Closed(1e6), "s";
        "a closed path flown in under 0.1 s is no flight; up to one lap in the longest run"
    CLIMB: "reference.climb_mps" in Closed(-100.0), Closed(100.0), "m/s";
        "faster than any multirotor climbs"
    EFFECTIVENESS: "faults[i].effectiveness, faults[i].amplitude" in Closed(0.0), Closed(1.0), "";
        "a fraction of the healthy actuator's output (spec §3.3)"
    FAULT_OMEGA: "faults[i].omega_radps" in Closed(1e-6), Closed(1e4), "rad/s";
        "from one cycle in 73 days, longer than the longest run, to 1.6 kHz, faster than any rotor's speed can follow"
    RAMP_S: "faults[i].ramp_s" in Closed(1e-6), Closed(1e6), "s";
        "a wear-out from one smallest step (1 µs) to the longest run"
    OUTER_GAIN: "outer_loop.kp, kd" in Closed(1e-6), Closed(1e3), "";
        "the position loop's gains (spec §5.3, > 0); the defaults are 1 and 2"
    OUTER_KI: "outer_loop.ki" in Closed(0.0), Closed(1e3), "";
        "the position loop's integral gain (>= 0); the default is 0.2"
    A_MAX: "outer_loop.a_max_mps2" in Closed(1e-3), Closed(100.0), "m/s²";
        "about 10 g of horizontal acceleration"
    ANG_MAX: "outer_loop.ang_max_rad" in Closed(1e-3), Open(1.5), "rad";
        "a tilt command below the 1.5 rad at which a run counts as lost (spec §5.2)"
    FILTER_OMEGA: "command_filter.omega_radps" in Closed(1e-3), Closed(1e4), "rad/s";
        "the command filter's natural frequency; the default is 10"
    FILTER_DAMPING: "command_filter.damping" in Closed(1e-3), Closed(100.0), "";
        "the command filter's damping ratio; the default is 1 (critical)"
}

/// The table of every bound as the README prints it (Markdown): [`BOUNDS`], then each built-in
/// gain's declared range ([`crate::sim::control::builtins`]; a relation to another gain is
/// added to its reason).
pub fn markdown_table() -> String {
    let mut out = String::from("| keys | range | unit | why |\n| --- | --- | --- | --- |\n");
    let mut row = |keys: &str, range: String, unit: &str, why: &str| {
        let unit = if unit.is_empty() { "-" } else { unit };
        out.push_str(&format!("| `{keys}` | {range} | {unit} | {why} |\n"));
    };
    for b in BOUNDS {
        row(b.keys, b.inequality("x"), b.unit, b.why);
    }
    for p in crate::sim::control::builtins::PARAMS {
        let keys = format!("controllers.{}.<ch>.{}", p.table, p.spec.name);
        let range = Bound { keys: "", min: p.spec.min, max: p.spec.max, unit: "", why: "" }.inequality("x");
        let why = match p.spec.relation_text() {
            Some(r) => format!("{}; and {r}", p.why),
            None => p.why.to_string(),
        };
        row(&keys, range, p.spec.unit, &why);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_are_open_or_closed_and_nan_is_never_inside() {
        assert!(MASS.contains(1e-3) && MASS.contains(1e4) && !MASS.contains(1e4 + 1.0));
        assert!(!ANG_MAX.contains(1.5) && ANG_MAX.contains(1.5f64.next_down()));
        assert!(!MASS.contains(f64::NAN));
        assert_eq!(MASS.check("mass_kg", f64::INFINITY), Err("must be a finite number (got inf)".to_string()));
        let rule = MASS.check("mass_kg", 1e300).err().unwrap_or_default();
        assert!(rule.starts_with("must satisfy 0.001 <= mass_kg <= 10000 (got 1e300): from a 1 g"), "{rule}");
    }

    #[test]
    fn numbers_print_plainly_unless_huge_or_tiny() {
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1.5), "1.5");
        assert_eq!(number(10000.0), "10000");
        assert_eq!(number(1e6), "1e6");
        assert_eq!(number(-1e6), "-1e6");
        assert_eq!(number(5e-324), "5e-324");
        assert_eq!(number(0.05), "0.05");
    }

    #[test]
    fn every_range_is_well_formed_and_explained() {
        for b in BOUNDS {
            assert!(b.min.value() < b.max.value(), "{}", b.keys);
            assert!(b.min.value().is_finite() && b.max.value().is_finite(), "{}", b.keys);
            assert!(!b.why.is_empty() && !b.keys.is_empty());
        }
    }
}
