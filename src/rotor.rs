//! Rotor description (MODEL.md §4, §5, §8): the data the thrust relation (M6) and the heave
//! derivative (M7) need, validated once; the blade-element closed forms for thrust at a given
//! collective (M6) and for torque (M8).

/// A rotor (SI units; angles in radians).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(C)]
pub struct Rotor {
    /// R, rotor radius, m (0.1 ..= 30).
    pub radius_m: f32,
    /// N_b, number of blades (2 ..= 12).
    pub blades: u8,
    /// σ, solidity (0.01 ..= 0.3).
    pub solidity: f32,
    /// a, blade-section lift slope, 1/rad (2 ..= 7).
    pub lift_slope_per_rad: f32,
    /// θ_tw, linear twist root to tip, rad (−0.5 ..= 0.2).
    pub twist_rad: f32,
    /// Ω, nominal rotor speed, rad/s (1 ..= 500).
    pub rotor_speed_rad_s: f32,
}

/// A rotor field named in a [`RotorError`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum RotorField {
    /// [`Rotor::radius_m`].
    RadiusM,
    /// [`Rotor::blades`].
    Blades,
    /// [`Rotor::solidity`].
    Solidity,
    /// [`Rotor::lift_slope_per_rad`].
    LiftSlopePerRad,
    /// [`Rotor::twist_rad`].
    TwistRad,
    /// [`Rotor::rotor_speed_rad_s`].
    RotorSpeedRadS,
}

impl RotorField {
    /// The field's name as written in rotor files.
    pub const fn name(self) -> &'static str {
        match self {
            RotorField::RadiusM => "radius_m",
            RotorField::Blades => "blades",
            RotorField::Solidity => "solidity",
            RotorField::LiftSlopePerRad => "lift_slope_per_rad",
            RotorField::TwistRad => "twist_rad",
            RotorField::RotorSpeedRadS => "rotor_speed_rad_s",
        }
    }
}

/// A rejected rotor field: `field` = `value` outside [`min`, `max`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RotorError {
    /// The field.
    pub field: RotorField,
    /// Its value.
    pub value: f32,
    /// Smallest accepted.
    pub min: f32,
    /// Largest accepted.
    pub max: f32,
}

impl core::fmt::Display for RotorError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{} = {} is outside the accepted range [{}, {}]", self.field.name(), self.value, self.min, self.max)
    }
}

impl core::error::Error for RotorError {}

fn range(field: RotorField, value: f32, min: f32, max: f32) -> Result<(), RotorError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(RotorError { field, value, min, max })
    }
}

impl Rotor {
    /// SA 365N Dauphin main rotor (MODEL.md §8; Ω = 36.65 rad/s, 350 rpm, is an assumption).
    pub const DAUPHIN: Rotor = Rotor {
        radius_m: 5.6,
        blades: 4,
        solidity: 0.083,
        lift_slope_per_rad: 5.73,
        twist_rad: -10.2 * core::f32::consts::PI / 180.0,
        rotor_speed_rad_s: 36.65,
    };
    /// Castles & Gray 6-ft model rotor, untwisted, 1200 rpm (MODEL.md §8; lift slope 5.73 is
    /// an assumption for NACA 0015).
    pub const CASTLES_GRAY: Rotor = Rotor {
        radius_m: 0.9144,
        blades: 3,
        solidity: 0.05,
        lift_slope_per_rad: 5.73,
        twist_rad: 0.0,
        rotor_speed_rad_s: 1200.0 * core::f32::consts::TAU / 60.0,
    };

    /// Checks every field against its accepted range.
    pub fn validate(&self) -> Result<(), RotorError> {
        let values = [
            self.radius_m,
            f32::from(self.blades),
            self.solidity,
            self.lift_slope_per_rad,
            self.twist_rad,
            self.rotor_speed_rad_s,
        ];
        for ((field, lo, hi), v) in Rotor::RANGES.into_iter().zip(values) {
            range(field, v, lo, hi)?;
        }
        Ok(())
    }

    /// The accepted range of each field, inclusive, in [`RotorField`]'s order: radius 0.1–30 m,
    /// blades 2–12, solidity 0.01–0.3, lift slope 2–7 /rad, twist −0.5–0.2 rad, rotor speed
    /// 1–500 rad/s.
    pub const RANGES: [(RotorField, f32, f32); 6] = [
        (RotorField::RadiusM, 0.1, 30.0),
        (RotorField::Blades, 2.0, 12.0),
        (RotorField::Solidity, 0.01, 0.3),
        (RotorField::LiftSlopePerRad, 2.0, 7.0),
        (RotorField::TwistRad, -0.5, 0.2),
        (RotorField::RotorSpeedRadS, 1.0, 500.0),
    ];

    /// A = π R², m².
    pub fn disk_area_m2(&self) -> f32 {
        core::f32::consts::PI * self.radius_m * self.radius_m
    }

    /// The constants every sample's conversions use, computed once.
    pub fn disk(&self) -> Disk {
        Disk { area_m2: self.disk_area_m2(), radius_m: self.radius_m, sigma_a: self.solidity * self.lift_slope_per_rad }
    }

    /// Hover induced velocity V_h = sqrt(T / (2 ρ A)), m/s (MODEL.md §1).
    pub fn hover_induced_velocity_m_s(&self, thrust_n: f32, density_kg_m3: f32) -> f32 {
        self.disk().hover_induced_velocity_m_s(thrust_n, density_kg_m3)
    }

    /// C_T = T / (ρ A (Ω R)²) (MODEL.md §1).
    pub fn thrust_coefficient(&self, thrust_n: f32, density_kg_m3: f32, rotor_speed_rad_s: f32) -> f32 {
        self.disk().thrust_coefficient(thrust_n, density_kg_m3, rotor_speed_rad_s)
    }
}

impl Rotor {
    /// (M6) C_T = (σ a / 2) [θ_0 (1/3 + μ²/2) + θ_tw (1/4 + μ²/4) − λ/2] at root collective
    /// θ_0 (rad), advance ratio μ = V_x / (Ω R) and inflow ratio λ = (V_z + V_i) / (Ω R)
    /// (V_z positive up, V_i positive down through the disk).
    pub fn thrust_coefficient_at_collective(&self, theta0_rad: f32, mu: f32, lambda: f32) -> f32 {
        let sigma_a = self.solidity * self.lift_slope_per_rad;
        let mu2 = mu * mu;
        0.5 * sigma_a * (theta0_rad * (1.0 / 3.0 + 0.5 * mu2) + self.twist_rad * (0.25 + 0.25 * mu2) - 0.5 * lambda)
    }

    /// (M8) C_Q = C_P = κ C_T (η + ν) sqrt(C_T / 2) + σ C_d0 (1 + 4.65 μ²) / 8: induced power
    /// (factor κ) at the total flow η + ν, plus profile power (drag coefficient C_d0) at advance
    /// ratio μ.
    pub fn torque_coefficient(&self, ct: f32, eta_plus_nu: f32, mu: f32, kappa: f32, cd0: f32) -> f32 {
        kappa * ct * eta_plus_nu * crate::support::math::sqrt(0.5 * ct)
            + self.solidity * cd0 * (1.0 + 4.65 * mu * mu) / 8.0
    }
}

/// A rotor's constants for the per-sample conversions ([`Rotor::disk`]): computed at
/// configuration, not at every sample.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Disk {
    /// A = π R², m².
    pub area_m2: f32,
    /// R, m.
    pub radius_m: f32,
    /// σa = solidity × lift-curve slope, per rad.
    pub sigma_a: f32,
}

impl Disk {
    /// Hover induced velocity V_h = sqrt(T / (2 ρ A)), m/s (MODEL.md §1).
    pub fn hover_induced_velocity_m_s(&self, thrust_n: f32, density_kg_m3: f32) -> f32 {
        crate::support::math::sqrt(thrust_n / (2.0 * density_kg_m3 * self.area_m2))
    }

    /// Tip speed Ω R, m/s.
    pub fn tip_speed_m_s(&self, rotor_speed_rad_s: f32) -> f32 {
        rotor_speed_rad_s * self.radius_m
    }

    /// C_T = T / (ρ A (Ω R)²) (MODEL.md §1).
    pub fn thrust_coefficient(&self, thrust_n: f32, density_kg_m3: f32, rotor_speed_rad_s: f32) -> f32 {
        let tip = self.tip_speed_m_s(rotor_speed_rad_s);
        thrust_n / (density_kg_m3 * self.area_m2 * tip * tip)
    }
}
