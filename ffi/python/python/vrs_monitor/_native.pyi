"""Type stubs of the compiled module (see the package's docstrings for the meaning)."""

from typing import Any, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

LEVELS: list[str]
BOUNDARY_NODES: int
CT_NODES: int
CT_RANGE: Tuple[float, float]
THRUST_MEASURED: int
THRUST_WEIGHT: int
OUTPUT_FIELDS: list[dict[str, str]]
INPUT_FIELDS: list[dict[str, str]]
INPUT_FLAGS: list[Tuple[str, int]]
STATUS_FLAGS: list[Tuple[str, int]]

class Outputs(TypedDict):
    """One update's outputs: the monitor's one schema (OUTPUT_FIELDS), in its order."""

    level: int
    raw_level: int
    input_flags: int
    eta: float
    mu_bar: float
    v_h_m_s: float
    ct: float
    vz_rate_m_s2: float
    time_to_warning_s: float
    nu_warning: float
    eta_plus_nu_warning: float
    one_plus_nu_eta_warning: float
    z_w_warning_per_s: float
    descent_margin_warning_m_s: float
    forward_speed_to_exit_warning_m_s: float
    status_warning: int
    inside_warning: bool
    nu_caution: float
    eta_plus_nu_caution: float
    one_plus_nu_eta_caution: float
    z_w_caution_per_s: float
    descent_margin_caution_m_s: float
    forward_speed_to_exit_caution_m_s: float
    status_caution: int
    inside_caution: bool
    johnson_2005_inside: bool

class VrsError(ValueError): ...

def inflow(
    eta: npt.NDArray[np.float32], mu_bar: npt.NDArray[np.float32], ct: npt.NDArray[np.float32], model: str, rings: int, blades: int
) -> dict[str, np.ndarray]: ...
def heave_stability_at(
    eta: npt.NDArray[np.float32],
    mu_bar: npt.NDArray[np.float32],
    ct: npt.NDArray[np.float32],
    rotor: str,
    density_kg_m3: Optional[float],
    model: str,
    rings: int,
) -> dict[str, np.ndarray]: ...
def rotor(spec: str) -> dict[str, Any]: ...
def rotor_airspeed(
    velocity_ned_m_s: Sequence[float], wind_ned_m_s: Sequence[float], q_body_to_ned: Sequence[float]
) -> Tuple[float, float]: ...
def jsbsim_aircraft(path: str) -> dict[str, Any]: ...
def preset(spec: str) -> dict[str, Any]: ...
def replay(
    time_s: npt.NDArray[np.float64],
    vx_m_s: npt.NDArray[np.float32],
    vz_m_s: npt.NDArray[np.float32],
    thrust_n: Optional[npt.NDArray[np.float32]],
    mass_kg: Optional[npt.NDArray[np.float32]],
    load_factor: Optional[npt.NDArray[np.float32]],
    density_kg_m3: Optional[npt.NDArray[np.float32]],
    rotor_speed_rad_s: Optional[npt.NDArray[np.float32]],
    rotor: str,
    model: str,
    velocity_filter_s: Optional[float],
    envelope: Optional[dict[str, Tuple[float, float]]],
    tables: Union["GroundTables", str, None],
) -> dict[str, Any]: ...

class GroundTables:
    """The ground tables of a rotor and preset across C_T, as the firmware compiles them in."""

    def __init__(
        self,
        rotor: str = "dauphin",
        preset: str = "calibrated",
        ct_range: Optional[Tuple[float, float]] = None,
        envelope: Optional[dict[str, Tuple[float, float]]] = None,
    ) -> None: ...
    @staticmethod
    def read(path: str) -> "GroundTables": ...
    @property
    def ct_nodes(self) -> npt.NDArray[np.float32]: ...
    @property
    def words(self) -> npt.NDArray[np.uint32]: ...
    @property
    def crc32(self) -> int: ...
    def at(self, ct: float) -> dict[str, Any]: ...
    def emit(self, language: str = "rust", name: str = "VRS_BOUNDARY_TABLES") -> str: ...

class Monitor:
    """The monitor, one sample at a time, as firmware runs it."""

    def __init__(
        self,
        rotor: str = "dauphin",
        model: str = "rvm-calibrated",
        velocity_filter_s: Optional[float] = None,
        envelope: Optional[dict[str, Tuple[float, float]]] = None,
        tables: Union[GroundTables, str, None] = None,
    ) -> None: ...
    def update(
        self,
        dt_s: float,
        vx_m_s: float,
        vz_m_s: float,
        thrust_n: Optional[float] = None,
        mass_kg: Optional[float] = None,
        load_factor: float = 1.0,
        density_kg_m3: Optional[float] = None,
        rotor_speed_rad_s: Optional[float] = None,
    ) -> Outputs: ...
    @property
    def level(self) -> int: ...
