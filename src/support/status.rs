//! Status flags returned with every evaluation: what was wrong with the inputs and what the
//! solvers had to do. A value always comes back; these flags say how far to trust it.

/// A set of status flags (a [`bitflags`] set over `u16`, serialised as the bits). `Status::OK`
/// is the empty set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Status(u16);

bitflags::bitflags! {
    impl Status: u16 {
        /// An input was NaN or infinite. The outputs are NaN: there is no meaningful value.
        const INPUT_NOT_FINITE = 1 << 0;
        /// An input was outside its accepted range and was clamped to it (ranges in
        /// [`crate::support::limits`]); the outputs are those of the clamped point.
        const INPUT_CLAMPED = 1 << 1;
        /// The ring equation (M3) has more than one root here (the turbulent-wake hysteresis),
        /// or a pair closer than the solver's scan resolves could not be excluded (no pair is
        /// missed); the root returned is the one chosen by [`crate::inflow::RootChoice`].
        const ROOT_NOT_UNIQUE = 1 << 2;
        /// A ring lay outside the tabulated domain; the far-field (|p|⁻³) scaling was used.
        const TABLE_DOMAIN_LEFT = 1 << 3;
        /// A solver reached its iteration bound before its tolerance (the RVM and (P13)
        /// solvers: never seen on the proven grid; the last iterate, still inside the root's
        /// bracket, is returned). The monitor's tracking sets it when a ring count's steps
        /// have been confined to a bracket for more than
        /// [`crate::inflow::rvm::StepGuard::MAX_BRACKETED_STEPS`] steps without settling. The blade-element rotor also sets it when its three-state
        /// fixed point did not settle or the C_T bisection ended on a jump of the element
        /// thrust (`bemt`).
        const NOT_CONVERGED = 1 << 4;
        /// A tracking solver (one fixed-cost step per update,
        /// [`crate::inflow::rvm::RingVortexModel::track`]) has not settled: its last step
        /// exceeded [`crate::inflow::TRACK_TOLERANCE`] · ν. The value is the latest iterate,
        /// inside the root's bracket; it settles within a few updates.
        const TRACKING = 1 << 5;
        /// The point is inside a boundary region that is still open at the end of its table
        /// ([`crate::stability::boundary::MU_BAR_SCAN_MAX`]): no forward speed within the
        /// table leaves it.
        const REGION_OPEN = 1 << 6;
        /// The inflow criteria are from an earlier sample's point (staggered tracking) that
        /// differs from this sample's enough to matter: ν there and here differ by more than
        /// [`crate::monitor::tracker::STALE_NU`] by the slopes, or η, μ̄ or C_T changed by more
        /// than the other bounds there. The verdict and margins are this sample's regardless.
        const STALE = 1 << 7;
        /// The monitor's sample was unusable (its [`crate::InputFlags`] say which input and
        /// why): the criteria carry no value (NaN, `None`), whatever the cause.
        const INPUTS_UNUSABLE = 1 << 8;
    }
}

impl Status {
    /// Nothing to report.
    pub const OK: Status = Status::empty();

    /// True when no flag is set.
    pub const fn is_ok(self) -> bool {
        self.is_empty()
    }

    /// True when the outputs carry no usable value (non-finite input).
    pub const fn is_unusable(self) -> bool {
        self.contains(Status::INPUT_NOT_FINITE)
    }

    /// Union of two sets.
    #[must_use]
    pub const fn with(self, other: Status) -> Status {
        self.union(other)
    }

    /// Adds `other` when `cond` holds.
    #[must_use]
    pub const fn with_if(self, other: Status, cond: bool) -> Status {
        if cond {
            self.union(other)
        } else {
            self
        }
    }
}

impl core::fmt::Display for Status {
    /// Flag names in lower case separated by `|`, or `ok`.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.is_ok() {
            return f.write_str("ok");
        }
        for (i, (name, _)) in self.iter_names().enumerate() {
            if i > 0 {
                f.write_str("|")?;
            }
            for c in name.chars() {
                core::fmt::Write::write_char(f, c.to_ascii_lowercase())?;
            }
        }
        Ok(())
    }
}
