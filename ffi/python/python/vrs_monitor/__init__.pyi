import enum
from typing import Any, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._native import BOUNDARY_NODES as BOUNDARY_NODES
from ._native import CT_NODES as CT_NODES
from ._native import CT_RANGE as CT_RANGE
from ._native import INPUT_FIELDS as INPUT_FIELDS
from ._native import LEVELS as LEVELS
from ._native import OUTPUT_FIELDS as OUTPUT_FIELDS
from ._native import THRUST_MEASURED as THRUST_MEASURED
from ._native import THRUST_WEIGHT as THRUST_WEIGHT
from ._native import GroundTables as GroundTables
from ._native import Monitor as Monitor
from ._native import Outputs as Outputs
from ._native import VrsError as VrsError
from ._native import jsbsim_aircraft as jsbsim_aircraft
from ._native import rotor_airspeed as rotor_airspeed

class InputFlags(enum.IntFlag): ...
class Status(enum.IntFlag): ...

ArrayLike = npt.ArrayLike

def inflow(
    eta: ArrayLike, mu_bar: ArrayLike = 0.0, ct: ArrayLike = 0.006, *, model: str = "rvm", preset: Optional[str] = None, rings: int = 2, blades: int = 4
) -> dict[str, np.ndarray]: ...
def heave_stability(
    eta: ArrayLike,
    mu_bar: ArrayLike = 0.0,
    ct: Optional[ArrayLike] = None,
    *,
    rotor: str = "dauphin",
    density_kg_m3: Optional[float] = None,
    model: str = "rvm",
    preset: Optional[str] = None,
    rings: int = 2,
) -> dict[str, np.ndarray]: ...
def rotor(spec: str = "dauphin") -> dict[str, Any]: ...
def preset(spec: str = "calibrated") -> dict[str, Any]: ...
def boundary(rotor: str = "dauphin", preset: str = "calibrated", ct: Optional[float] = None) -> dict[str, Any]: ...
def replay(
    time_s: ArrayLike,
    vx_m_s: ArrayLike,
    vz_m_s: ArrayLike,
    *,
    thrust_n: Optional[ArrayLike] = None,
    mass_kg: Optional[ArrayLike] = None,
    load_factor: Optional[ArrayLike] = None,
    density_kg_m3: Optional[ArrayLike] = None,
    rotor_speed_rad_s: Optional[ArrayLike] = None,
    rotor: str = "dauphin",
    model: str = "rvm-calibrated",
    preset: Optional[str] = None,
    velocity_filter_s: Optional[float] = None,
    envelope: Optional[dict[str, Tuple[float, float]]] = None,
    tables: Union[GroundTables, str, None] = None,
) -> dict[str, Any]: ...
def level_names(codes: ArrayLike) -> npt.NDArray[np.str_]: ...
