# Type stubs of porebed.closures (paper Eq. 1, -dp/dx = A mu v + B rho v^2; SI units).
from typing import Dict, List, NamedTuple, Optional, Tuple

from ._common import Error as Error
from .distribution import Distribution

class Coefficients(NamedTuple):
    A: float
    B: float

class TortuosityCorrelation(NamedTuple):
    key: str
    name: str
    reference: str
    formula: str
    kind: str
    quantity: str
    parameter_name: str
    confirmation: str
    porosity_min: float
    porosity_max: float
    parameter: float
    parameter_min: float
    parameter_max: float

def closure_value_keys() -> Tuple[str, ...]: ...
def closure_value_units() -> Dict[str, str]: ...
def closure_coefficients(law: int, porosity: float, d32: float, tau: float = ...) -> Coefficients: ...
def kozeny_carman(porosity: float, s0_carman: float, k0: float = ...,
                  tau_factor: float = ...) -> float: ...
def pressure_gradient(A: float, B: float, mu: float, rho: float, velocity: float) -> float: ...
def openfoam_entry(A: float, B: float, zone_name: str, cell_zone: str) -> str: ...
def closure_for_distribution(distribution: Distribution, law: int, porosity: float, *,
                             mu: float, rho: float, velocity: float,
                             tau: float = ...) -> Dict[str, float]: ...
def closure_runtime(law: int, d_mean: float, sigma: float, porosity: float, *, mu: float,
                    rho: float, velocity: float, tau: float = ...) -> Dict[str, float]: ...
def tortuosity_correlations() -> List[TortuosityCorrelation]: ...
def tortuosity(key: str, porosity: float, parameter: Optional[float] = ...) -> float: ...

__all__: list[str]
