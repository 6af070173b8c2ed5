//! Status flags returned with every evaluation: what was wrong with the inputs and what the
//! solvers had to do. A value always comes back; these flags say how far to trust it.

/// A set of status flags (bit set). `Status::OK` is the empty set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Status(u16);

impl Status {
    /// Nothing to report.
    pub const OK: Status = Status(0);
    /// An input was NaN or infinite. The outputs are NaN: there is no meaningful value.
    pub const INPUT_NOT_FINITE: Status = Status(1 << 0);
    /// An input was outside its accepted range and was clamped to it (ranges in
    /// [`crate::support::limits`]); the outputs are those of the clamped point.
    pub const INPUT_CLAMPED: Status = Status(1 << 1);
    /// The ring equation (M3) has more than one root here (the turbulent-wake hysteresis);
    /// the root returned is the one chosen by [`crate::inflow::RootChoice`].
    pub const ROOT_NOT_UNIQUE: Status = Status(1 << 2);
    /// A ring lay outside the tabulated domain; the far-field (|p|⁻³) scaling was used.
    pub const TABLE_DOMAIN_LEFT: Status = Status(1 << 3);
    /// A solver reached its iteration bound before its tolerance (the RVM and (P13) solvers:
    /// never seen on the proven grid; the last iterate, still inside the root's bracket, is
    /// returned). The blade-element rotor also sets it when its three-state fixed point did not
    /// settle or the C_T bisection ended on a jump of the element thrust (`bemt`).
    pub const NOT_CONVERGED: Status = Status(1 << 4);
    /// A tracking solver (one fixed-cost step per update, [`crate::inflow::rvm::RingVortexModel::track`])
    /// has not settled: its last step exceeded [`crate::inflow::TRACK_TOLERANCE`] · ν. The value
    /// is the latest iterate, inside the root's bracket; it settles within a few updates.
    pub const TRACKING: Status = Status(1 << 5);
    /// The point is inside a boundary region that is still open at the end of its table
    /// ([`crate::stability::boundary::MU_BAR_SCAN_MAX`]): no forward speed within the table leaves it.
    pub const REGION_OPEN: Status = Status(1 << 6);

    /// All flags, with their names (for display and logs).
    pub const NAMED: [(Status, &'static str); 7] = [
        (Status::INPUT_NOT_FINITE, "input_not_finite"),
        (Status::INPUT_CLAMPED, "input_clamped"),
        (Status::ROOT_NOT_UNIQUE, "root_not_unique"),
        (Status::TABLE_DOMAIN_LEFT, "table_domain_left"),
        (Status::NOT_CONVERGED, "not_converged"),
        (Status::TRACKING, "tracking"),
        (Status::REGION_OPEN, "region_open"),
    ];

    /// The raw bits.
    pub const fn bits(self) -> u16 {
        self.0
    }

    /// True when no flag is set.
    pub const fn is_ok(self) -> bool {
        self.0 == 0
    }

    /// True when every flag of `other` is set in `self`.
    pub const fn contains(self, other: Status) -> bool {
        self.0 & other.0 == other.0
    }

    /// True when the outputs carry no usable value (non-finite input).
    pub const fn is_unusable(self) -> bool {
        self.contains(Status::INPUT_NOT_FINITE)
    }

    /// Union of two sets.
    #[must_use]
    pub const fn with(self, other: Status) -> Status {
        Status(self.0 | other.0)
    }

    /// Adds `other` when `cond` holds.
    #[must_use]
    pub const fn with_if(self, other: Status, cond: bool) -> Status {
        if cond {
            self.with(other)
        } else {
            self
        }
    }
}

impl core::ops::BitOr for Status {
    type Output = Status;
    fn bitor(self, rhs: Status) -> Status {
        self.with(rhs)
    }
}

impl core::ops::BitOrAssign for Status {
    fn bitor_assign(&mut self, rhs: Status) {
        *self = self.with(rhs);
    }
}

impl core::fmt::Display for Status {
    /// Flag names separated by `|`, or `ok`.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.is_ok() {
            return f.write_str("ok");
        }
        let mut first = true;
        for (flag, name) in Status::NAMED {
            if self.contains(flag) {
                if !first {
                    f.write_str("|")?;
                }
                f.write_str(name)?;
                first = false;
            }
        }
        Ok(())
    }
}
