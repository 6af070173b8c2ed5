"""Type stubs of the compiled module (see the package's docstrings for the meaning)."""

from typing import Any, Optional, Tuple

import numpy as np
import numpy.typing as npt

LEVELS: list[str]
BOUNDARY_NODES: int
CT_NODES: int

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
) -> dict[str, Any]: ...

class GroundTables:
    """The ground tables of a rotor and preset across C_T, as the firmware compiles them in."""

    def __init__(self, rotor: str = "dauphin", preset: str = "calibrated", ct_range: Optional[Tuple[float, float]] = None) -> None: ...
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

    def __init__(self, rotor: str = "dauphin", model: str = "rvm-calibrated", velocity_filter_s: Optional[float] = None) -> None: ...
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
    ) -> dict[str, Any]: ...
    @property
    def level(self) -> int: ...
