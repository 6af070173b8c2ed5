//! Rotor-frame airspeed from navigation data: earth-frame velocity, wind estimate and
//! attitude to the monitor's V_x (in-plane) and V_z (axial, positive up).
//!
//! The attitude is a unit quaternion (no trigonometry: `libm`'s f32 sine and cosine compute in
//! double precision internally, which the single-precision target must avoid). The rotor axis
//! is the body z axis; for a shaft tilted in the body, rotate the quaternion by the tilt once.

/// Rotor-frame airspeed components, m/s.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RotorAirspeed {
    /// In-plane (edgewise) airspeed magnitude, m/s (≥ 0).
    pub vx_m_s: f32,
    /// Axial airspeed along the rotor shaft, m/s, positive when the rotor climbs relative to
    /// the air (MODEL.md §1).
    pub vz_m_s: f32,
}

/// V_x, V_z of the rotor from the earth-frame velocity and wind (both NED: north, east, down,
/// m/s) and the attitude quaternion `q = [w, x, y, z]` rotating body axes to NED (unit norm;
/// it is normalised here). The air-relative velocity v − w is rotated into body axes (x fwd,
/// y right, z down): V_x = |(u, v)|, V_z = −w_body.
pub fn rotor_airspeed(velocity_ned_m_s: [f32; 3], wind_ned_m_s: [f32; 3], q_body_to_ned: [f32; 4]) -> RotorAirspeed {
    let a = [
        velocity_ned_m_s[0] - wind_ned_m_s[0],
        velocity_ned_m_s[1] - wind_ned_m_s[1],
        velocity_ned_m_s[2] - wind_ned_m_s[2],
    ];
    let [w, x, y, z] = q_body_to_ned;
    let n = crate::support::math::sqrt(w * w + x * x + y * y + z * z);
    let (w, x, y, z) = if n > 0.0 { (w / n, x / n, y / n, z / n) } else { (1.0, 0.0, 0.0, 0.0) };
    // Body components = Rᵀ · NED, R the body-to-NED direction-cosine matrix of q.
    let r = [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y)],
        [2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x)],
        [2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)],
    ];
    let body = |j: usize| r[0][j] * a[0] + r[1][j] * a[1] + r[2][j] * a[2];
    let (u, v, wb) = (body(0), body(1), body(2));
    RotorAirspeed { vx_m_s: crate::support::math::sqrt(u * u + v * v), vz_m_s: -wb }
}
